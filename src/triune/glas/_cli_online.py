"""``triune glas online``: the on-line agent learning a task by acting in it, one or a sweep."""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
import time
from dataclasses import replace
from functools import partial
from typing import Any

from triune._extras import require
from triune._files import check_output
from triune._parallel import spread
from triune.core import Event
from triune.errors import StateError, ValidationError
from triune.glas._executive import EpsilonGreedy, TreeLearned
from triune.glas._learn import parse_seeds
from triune.glas._online import AgentConfig
from triune.glas._render import tree_text
from triune.trace import TraceRecorder


def run_online(args: argparse.Namespace) -> int:
    """``triune glas online``: one agent (checkpointed, resumed, recorded) or a sweep of seeds."""
    require(("gym",), "the on-line agent")
    import triune.envs  # noqa: F401  # registers triune/OneTwoAX-v0
    from triune.glas import OnlineAgent

    if args.seeds is not None:
        return _online_sweep(args)
    if args.jobs > 1 or args.dask:
        raise ValidationError("--jobs and --dask spread a sweep: give --seeds too")
    if args.checkpoint:
        check_output(args.checkpoint, (".json",))
    if args.resume:
        agent = OnlineAgent.resume(args.resume)
    else:
        config, kwargs = _online_config(args)
        try:
            agent = OnlineAgent(args.env, config, **kwargs)
        except Exception as exc:
            if type(exc).__module__.startswith("gymnasium"):
                raise ValidationError(f"--env {args.env}: {exc}") from exc
            raise
    if not args.json:
        print(
            f"{'iteration':>9}  {'events':>6}  {'F_i':>6}  {'N':>3}  {'ε':>6}  "
            f"{'accuracy':>8}  {'targets':>7}  {'seconds':>7}"
        )
    # Printed by the loop, not by the subscriber: a reader gone away (``| head``) must stop
    # the run, and the mind's events keep going whatever a subscriber raises.
    learned: list[Any] = []
    agent.mind.events.subscribe(learned.append, kinds=[TreeLearned])
    with contextlib.ExitStack() as stack:
        if args.record:
            stack.enter_context(TraceRecorder.of_mind(args.record, agent.mind))
        while agent.events < args.events:
            agent.step()
            for event in learned:
                _print_iteration(event, args.json)
            learned.clear()
            if agent.mind.failure_count:
                failure = agent.mind.errors[0]
                print(f"triune: the agent failed: {failure}\n{failure.traceback}", file=sys.stderr)
                return 1
    if args.checkpoint:
        agent.checkpoint(args.checkpoint)
    if not args.json and agent.tree is not None:
        print()
        print(tree_text(agent.tree, f"the tree in use after {agent.events} events"))
    return 0


def _online_config(args: argparse.Namespace) -> tuple[AgentConfig, dict[str, Any]]:
    kwargs: dict[str, Any] = {}
    if args.generator is not None:
        kwargs["generator"] = args.generator
    config = AgentConfig(
        seed=args.seed,
        every=args.every,
        exploration=EpsilonGreedy(args.epsilon_start, args.epsilon_decay, args.epsilon_floor),
        profile=args.profile,
    )
    return config, kwargs


def _online_sweep(args: argparse.Namespace) -> int:
    for flag, value in (
        ("--checkpoint", args.checkpoint),
        ("--resume", args.resume),
        ("--record", args.record),
    ):
        if value:
            raise ValidationError(f"{flag} is for one agent; a sweep with --seeds runs many")
    seeds = parse_seeds(args.seeds)
    config, kwargs = _online_config(args)
    import gymnasium as gym

    try:
        gym.spec(args.env)  # an unknown id fails here, before any run
    except gym.error.Error as exc:
        raise ValidationError(f"--env {args.env}: {exc}") from None
    if not args.json:
        print(
            f"{'seed':>6}  {'events':>6}  {'iterations':>10}  {'F_i':>6}  {'N':>3}  "
            f"{'accuracy':>8}  {'targets':>7}  {'seconds':>7}"
        )
    run = partial(online_run, args.env, config, kwargs, args.events)
    with spread(args.jobs, args.dask) as mapper:
        for result in mapper(run, seeds):
            _print_online_run(result, args.json)
    return 0


def online_run(
    env: str, config: AgentConfig, env_kwargs: dict[str, Any], events: int, seed: int
) -> dict[str, Any]:
    """One agent of a sweep: ``config`` with ``seed``, stepped until ``events`` events."""
    import triune.envs  # noqa: F401  # registers triune/OneTwoAX-v0 in this process
    from triune.glas import OnlineAgent

    start = time.perf_counter()
    agent = OnlineAgent(env, replace(config, seed=seed), **env_kwargs)
    while agent.events < events:
        agent.step()
        if agent.mind.failure_count:
            raise StateError(f"the agent of seed {seed} failed: {agent.mind.errors[0]}")
    return {
        "seed": seed,
        "events": agent.events,
        "iterations": [it.to_json() for it in agent.iterations],
        "seconds": time.perf_counter() - start,
    }


def _print_online_run(result: dict[str, Any], as_json: bool) -> None:
    if as_json:
        print(json.dumps({k: result[k] for k in ("seed", "events", "iterations")}), flush=True)
        return
    last = result["iterations"][-1] if result["iterations"] else None
    if last is None:
        print(f"{result['seed']:>6}  {result['events']:>6}  {0:>10}  no tree yet", flush=True)
        return
    accuracy = "—" if last["accuracy"] is None else f"{last['accuracy']:.1%}"
    targets = "—" if last["target_accuracy"] is None else f"{last['target_accuracy']:.0%}"
    print(
        f"{result['seed']:>6}  {result['events']:>6}  {len(result['iterations']):>10}  "
        f"{last['normalized_fitness']:>6.3f}  {last['nodes']:>3}  {accuracy:>8}  {targets:>7}  "
        f"{result['seconds']:>7.2f}",
        flush=True,
    )


def _print_iteration(event: Event, as_json: bool) -> None:
    assert isinstance(event, TreeLearned)
    it = event.iteration
    if as_json:
        print(json.dumps(it.to_json()), flush=True)
        return
    accuracy = "—" if it.accuracy is None else f"{it.accuracy:.1%}"
    targets = "—" if it.target_accuracy is None else f"{it.target_accuracy:.0%}"
    print(
        f"{it.iteration:>9}  {it.events:>6}  {it.normalized_fitness:>6.3f}  "
        f"{it.nodes:>3}  {it.exploration:>6.3f}  {accuracy:>8}  {targets:>7}  "
        f"{it.seconds:>7.2f}",
        flush=True,
    )
