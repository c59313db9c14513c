"use strict";
// The page shows only what the server has, and acts only on what it shows: every command
// carries the version of the view on the screen, and the server refuses (409) a command for
// a view that has changed since. While the page is not following the server (loading, or its
// event stream is down), it shows no box, says so, and sends nothing.
const KEYS = { "1": "move", "ArrowRight": "move", " ": "move",
               "2": "select", "Enter": "select",
               "3": "cancel", "Escape": "cancel", "Backspace": "cancel" };
const RETRY_MS = [250, 500, 1000, 2000, 4000];
const RECONNECTING = "Reconnecting to the screen… nothing you press is sent until then.";

let view = null;      // the last view the server sent
let live = false;     // whether the event stream is open, so that the view is current
let retries = 0;
let stream = null;
let notice = "";      // what the page itself has to say, until the next command

function describe(event) {
  const { step, event: kind, ...rest } = event;
  const details = Object.entries(rest).map(([k, v]) => `${k}=${JSON.stringify(v)}`).join(" ");
  return `step ${step}: ${kind} ${details}`;
}

function setLive(now, why) {
  live = now;
  document.body.classList.toggle("stale", !now);
  document.getElementById("connection").textContent = now ? "" : why;
  if (view) render();
}

function show(next) {
  if (view && next.version < view.version) return;  // an answer overtaken by a newer view
  view = next;
  render();
}

function render() {
  document.getElementById("room").textContent = view.room;
  document.getElementById("path").textContent = view.path.length ? view.path.join(" → ") : "—";
  document.getElementById("suggestion").textContent = view.suggestion || "none yet";
  document.getElementById("interactions").textContent = view.interactions;
  document.getElementById("sweep").textContent = view.sweep;
  document.getElementById("reason").textContent = view.reason ? "Why: " + view.reason : "";
  document.getElementById("title").textContent = view.title;
  document.getElementById("message").textContent = notice || view.message;
  const grid = document.getElementById("grid");
  grid.dataset.version = view.version;
  grid.replaceChildren(...view.options.map((option, i) => {
    const cell = document.createElement("div");
    cell.className = "cell";
    cell.dataset.key = option.key;
    let label = option.label;
    if (option.key === "ACCEPT_SUGGESTION" && view.suggestion) {
      label += ": " + view.suggestion;
      cell.classList.add("suggested");
    }
    cell.textContent = label;
    if (live && i === view.box) {  // a stale page shows no box: it may have moved since
      cell.classList.add("marked");
      cell.setAttribute("aria-selected", "true");
    }
    return cell;
  }));
  document.getElementById("events").replaceChildren(...view.events.map(e => {
    const item = document.createElement("li");
    item.textContent = describe(e);
    return item;
  }));
}

// "shown", "signed-out" or "failed"
async function fetchState() {
  try {
    const answer = await fetch("/state");
    if (answer.status === 401) return "signed-out";
    if (!answer.ok) return "failed";
    show(await answer.json());
    return "shown";
  } catch (error) {
    return "failed";
  }
}

function signedOut() {
  if (stream) { stream.close(); stream = null; }
  setLive(false, "Signed out: open the sign-in address the screen printed when it started.");
}

function follow() {
  stream = new EventSource("/events");
  stream.onopen = () => { retries = 0; };
  stream.onmessage = message => {
    show(JSON.parse(message.data));  // the first message is the whole view, as it is now
    if (!live) setLive(true, "");
  };
  stream.onerror = () => {
    stream.close();
    stream = null;
    setLive(false, RECONNECTING);
    const wait = RETRY_MS[Math.min(retries, RETRY_MS.length - 1)];
    retries += 1;
    setTimeout(reconnect, wait);
  };
}

async function reconnect() {
  const state = await fetchState();
  if (state === "signed-out") signedOut();
  else follow();
}

async function send(channel) {
  if (!live || !view) return;  // a stale view: the user may not see what the server has
  notice = "";
  render();
  let answer;
  try {
    answer = await fetch("/channel/" + channel, {
      method: "POST",
      headers: { "Content-Type": "application/json" },
      body: JSON.stringify({ version: view.version }),
    });
  } catch (error) {
    return;  // the stream's end says so, and the page reconnects
  }
  if (answer.status === 401) { signedOut(); return; }
  const body = await answer.json();
  if (answer.status === 409) {
    notice = "The screen changed before your command arrived: nothing was done.";
    show(body.view);
  } else if (answer.ok) {
    show(body);
  } else {
    notice = body.error;
    render();
  }
}

document.addEventListener("keydown", e => {
  const channel = KEYS[e.key];
  if (channel) { e.preventDefault(); send(channel); }
});
for (const button of document.querySelectorAll("#channels button")) {
  button.addEventListener("click", () => send(button.dataset.channel));
}
setLive(false, "Connecting to the screen… nothing you press is sent until then.");
reconnect();
