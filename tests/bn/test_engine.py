"""The engine against steps computed by hand from the equations of docs/bn.md.

Parameters throughout: φ = 0.1, γ = 0.01, δ = 0.02 (the thesis' values), π = 0.5,
so φ/γ = 10 and δ/γ = 2.
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.bn.reference import ReferenceNetwork
from triune.bn import (
    MAES,
    SPBN,
    Behavior,
    BehaviorNetwork,
    Goals,
    NetworkStepped,
    Parameters,
    Recorder,
    explain,
    weaker,
)
from triune.errors import StateError, ValidationError

TOL = 1e-12


def explorer(soft: bool, theta: float = 1.0) -> BehaviorNetwork:
    """Table 4.1 (soft=False: EAT needs hungry) or Table 4.2 (hungry is EAT's soft precondition)."""
    eat = (
        Behavior("EAT", ["foundFood"], ["hungry"], ["not_hungry"], ["hungry"])
        if soft
        else Behavior("EAT", ["hungry", "foundFood"], [], ["not_hungry"], ["hungry"])
    )
    return BehaviorNetwork(
        [
            Behavior("EXPLORE", ["not_hungry"], [], ["exploring", "hungry"], ["not_hungry"]),
            Behavior("FORAGE", ["hungry"], [], ["foundFood"], ["exploring"]),
            eat,
        ],
        Parameters(theta=theta, mode=SPBN if soft else MAES),
        goals=Goals(permanent=["exploring", "not_hungry"]),
    )


def activations(net: BehaviorNetwork) -> list[float]:
    return [net.activation(n) for n in ("EXPLORE", "FORAGE", "EAT")]


def test_table_4_1_fed_and_idle() -> None:
    """Maes' network (Table 4.1), S = {not_hungry}, G = {exploring, not_hungry}.

    Counts: M(not_hungry) = {EXPLORE}, M(hungry) = {FORAGE, EAT}, M(foundFood) = {EAT};
    A(exploring) = A(hungry) = {EXPLORE}, A(foundFood) = {FORAGE}, A(not_hungry) = {EAT};
    |c|: 1, 1, 2; |a|: 2, 1, 1. Only EXPLORE is executable. No conflicter link is
    active: the only true proposition, not_hungry, is deleted by EXPLORE itself.

    Step 1 (α = 0): state(EXPLORE) = 0.1/1/1 = 0.1; goals(EXPLORE) = 0.01/1/2 = 0.005,
      goals(EAT) = 0.01/1/1 = 0.01. α = (0.105, 0, 0.01); total 0.115 < n·π = 1.5.
      θ_now = 1: nothing selected, θ_now → 0.9.
    Step 2: backward from EAT (not executable) through hungry to EXPLORE: 0.01/1/2 = 0.005,
      through foundFood to FORAGE: 0.01/1/1 = 0.01. Forward from EXPLORE through hungry:
      to FORAGE 0.105·10/2/1 = 0.525, to EAT 0.105·10/2/2 = 0.2625.
      EXPLORE = 0.105 + 0.1 + 0.005 + 0.005 = 0.215; FORAGE = 0.01 + 0.525 = 0.535;
      EAT = 0.01 + 0.01 + 0.2625 = 0.2825; total 1.0325 < 1.5. θ_now 0.9 → 0.81.
    Step 3: backward FORAGE→EXPLORE 0.535/2 = 0.2675; EAT→EXPLORE 0.2825/2 = 0.14125;
      EAT→FORAGE 0.2825. Forward EXPLORE→FORAGE 0.215·5 = 1.075, →EAT 0.215·2.5 = 0.5375.
      Raw: EXPLORE 0.215 + 0.105 + 0.2675 + 0.14125 = 0.72875; FORAGE 0.535 + 0.2825 + 1.075
      = 1.8925; EAT 0.2825 + 0.01 + 0.5375 = 0.83. Total 3.45125 > 1.5: each is scaled by
      1.5/3.45125. EXPLORE 0.3167... < θ_now = 0.81: nothing selected, θ_now → 0.729.
    """
    net = explorer(soft=False)
    net.set_state(["not_hungry"])
    first, second, third = net.run(3)
    assert first.activation.tolist() == pytest.approx([0.105, 0.0, 0.01], abs=TOL)
    assert second.activation.tolist() == pytest.approx([0.215, 0.535, 0.2825], abs=TOL)
    scale = 1.5 / 3.45125
    assert third.terms.scale == pytest.approx(scale, abs=TOL)
    assert third.activation.tolist() == pytest.approx(
        [0.72875 * scale, 1.8925 * scale, 0.83 * scale], abs=TOL
    )
    assert [r.selected for r in (first, second, third)] == [None, None, None]
    assert [r.theta for r in (first, second, third)] == pytest.approx([0.9, 0.81, 0.729], abs=TOL)
    assert second.terms.backward.tolist() == pytest.approx([0.005, 0.01, 0.0], abs=TOL)
    assert second.terms.forward.tolist() == pytest.approx([0.0, 0.525, 0.2625], abs=TOL)


def test_found_food_while_fed_maes_explores() -> None:
    """Table 4.1 with θ = 0.3 and S = {not_hungry, foundFood}: EAT is never executable.

    Step 1: EXPLORE 0.1 + 0.005 = 0.105; EAT state 0.1/1/2 = 0.05 (foundFood, one of
      its two preconditions) + goals 0.01 = 0.06. θ_now 0.3 → 0.27.
    Step 2: backward from EAT through hungry (foundFood is true, so not that one) to
      EXPLORE: 0.06/1/2 = 0.03. Forward from EXPLORE: FORAGE 0.525, EAT 0.2625.
      EXPLORE = 0.105 + 0.105 + 0.03 = 0.24 < θ_now 0.27: nothing; θ_now → 0.243.
      FORAGE = 0.525; EAT = 0.06 + 0.06 + 0.2625 = 0.3825 (not executable).
    Step 3: backward FORAGE→EXPLORE 0.2625, EAT→EXPLORE 0.19125; forward EXPLORE→FORAGE
      0.24·5 = 1.2, →EAT 0.24·2.5 = 0.6. Raw: EXPLORE 0.24 + 0.105 + 0.2625 + 0.19125
      = 0.79875; FORAGE 0.525 + 1.2 = 1.725; EAT 0.3825 + 0.06 + 0.6 = 1.0425; total
      3.56625, scaled by 1.5/3.56625: EXPLORE 0.33596... ≥ 0.243 and executable, so
      EXPLORE is selected (EAT is higher but cannot run); its activation resets to 0.
    """
    net = explorer(soft=False, theta=0.3)
    net.set_state(["not_hungry", "foundFood"])
    first, second, third = net.run(3)
    assert first.activation.tolist() == pytest.approx([0.105, 0.0, 0.06], abs=TOL)
    assert second.activation.tolist() == pytest.approx([0.24, 0.525, 0.3825], abs=TOL)
    assert (first.selected, second.selected) == (None, None)
    scale = 1.5 / 3.56625
    assert third.selected == "EXPLORE"
    assert third.selected_activation == pytest.approx(0.79875 * scale, abs=TOL)
    assert third.activation.tolist() == pytest.approx([0.0, 1.725 * scale, 1.0425 * scale], abs=TOL)
    assert (third.theta_before, third.theta) == pytest.approx((0.243, 0.3), abs=TOL)


def test_found_food_while_fed_spbn_eats() -> None:
    """Table 4.2 with θ = 0.3 and S = {not_hungry, foundFood}: EAT is executable.

    M(hungry) = {FORAGE, EAT}; EAT's preconditions for energy are foundFood and hungry
    (|c| + |s| = 2). Executable: EXPLORE and EAT.
    Step 1: as for Table 4.1: (0.105, 0, 0.06). θ_now → 0.27.
    Step 2: no backward spreading (FORAGE, the one non-executable, has α = 0); forward
      EXPLORE→FORAGE 0.525, →EAT 0.2625; EAT adds not_hungry, which is true, so it
      spreads nothing. EXPLORE 0.21, FORAGE 0.525, EAT 0.06 + 0.06 + 0.2625 = 0.3825
      ≥ θ_now 0.27: EAT is selected and reset to 0, θ_now → 0.3.
    Step 3: backward FORAGE→EXPLORE 0.2625; forward EXPLORE→FORAGE 1.05, →EAT 0.525.
      Raw: EXPLORE 0.21 + 0.105 + 0.2625 = 0.5775; FORAGE 0.525 + 1.05 = 1.575;
      EAT 0 + 0.06 + 0.525 = 0.585; total 2.7375 → scaled by 1.5/2.7375: EXPLORE
      0.31644, EAT 0.32055, both ≥ 0.3: EAT, the higher, is selected again.
    """
    net = explorer(soft=True, theta=0.3)
    net.set_state(["not_hungry", "foundFood"])
    first, second, third = net.run(3)
    assert first.activation.tolist() == pytest.approx([0.105, 0.0, 0.06], abs=TOL)
    assert second.selected == "EAT"
    assert second.selected_activation == pytest.approx(0.3825, abs=TOL)
    assert second.activation.tolist() == pytest.approx([0.21, 0.525, 0.0], abs=TOL)
    scale = 1.5 / 2.7375
    assert third.selected == "EAT"
    assert third.selected_activation == pytest.approx(0.585 * scale, abs=TOL)
    assert third.activation.tolist() == pytest.approx([0.5775 * scale, 1.575 * scale, 0.0], abs=TOL)


def test_conflicters_and_protected_goals() -> None:
    """Two behaviors that undo each other's true precondition, one goal protected.

    A: c = {p}, a = {q}, d = {r}.  B: c = {r}, a = {s}, d = {p}.  S = {p, r},
    G = {q, s}, P = {p}, so R = {p}; n·π = 1. Start from α = (0.3, 0.2).
    Step 1: state 0.1 each, goals 0.01 each, protect(B) = δ/|U(p)|/|d_B| = 0.02.
      take(A→B) through p: 0.3·2/1/1 = 0.6, capped at α_B = 0.2. take(B→A) through r:
      B is weaker (0.2 < 0.3) and A deletes r, a true precondition of B: B takes nothing.
      A = 0.3 + 0.11 = 0.41; B = 0.2 + 0.11 − 0.02 − 0.2 = 0.09.
    Step 2: take(A→B) = min(0.82, 0.09) = 0.09: A = 0.52, B = 0.09 + 0.09 − 0.09 = 0.09.
    Step 3: A = 0.63, B = 0.09; θ_now stays above them (1, 0.9, 0.81): nothing selected.
    """
    net = BehaviorNetwork(
        [Behavior("A", ["p"], [], ["q"], ["r"]), Behavior("B", ["r"], [], ["s"], ["p"])],
        state=["p", "r"],
        goals=Goals(permanent=["q", "s"], protected=["p"]),
    )
    net.set_activation("A", 0.3)
    net.set_activation("B", 0.2)
    first, second, third = net.run(3)
    assert first.terms.take.tolist() == pytest.approx([0.0, 0.2], abs=TOL)
    assert first.terms.protect.tolist() == pytest.approx([0.0, 0.02], abs=TOL)
    assert first.activation.tolist() == pytest.approx([0.41, 0.09], abs=TOL)
    assert second.activation.tolist() == pytest.approx([0.52, 0.09], abs=TOL)
    assert third.activation.tolist() == pytest.approx([0.63, 0.09], abs=TOL)
    assert [r.selected for r in (first, second, third)] == [None, None, None]


def test_with_soft_off_soft_preconditions_are_ignored_entirely() -> None:
    """EAT with soft precondition hungry, S = {hungry}, no goals.

    soft=True: M(hungry) = {EAT, OTHER}, |c|+|s| of EAT = 2: state(EAT) = 0.1/2/2 = 0.025.
    soft=False: M(hungry) = {OTHER}, EAT's only precondition is foundFood (false):
    state(EAT) = 0, and OTHER gets 0.1/1/1 = 0.1 instead of 0.1/2/1 = 0.05.
    """
    behaviors = [
        Behavior("EAT", ["foundFood"], ["hungry"], ["x"], []),
        Behavior("OTHER", ["hungry"], [], ["y"], []),
    ]
    soft = BehaviorNetwork(behaviors, state=["hungry"]).step()
    maes = BehaviorNetwork(behaviors, Parameters(mode=MAES), state=["hungry"]).step()
    assert soft.terms.state.tolist() == pytest.approx([0.025, 0.05], abs=TOL)
    assert maes.terms.state.tolist() == pytest.approx([0.0, 0.1], abs=TOL)


def test_a_once_only_goal_disappears_after_it_is_observed_true() -> None:
    net = BehaviorNetwork(
        [Behavior("DRINK", [], [], ["DO_WATER"], [])],
        goals=Goals(once_only=["DO_WATER"]),
    )
    assert net.step().terms.goals.tolist() == [0.01]
    net.update_state(set=["DO_WATER"])
    result = net.step()
    assert result.achieved == ("DO_WATER",) and result.terms.goals.tolist() == [0.0]
    net.update_state(unset=["DO_WATER"])
    assert net.step().terms.goals.tolist() == [0.0]
    assert net.goals.achieved == ["DO_WATER"] and "DO_WATER" not in net.goals.current()


def test_an_agent_with_no_state_and_no_goals_stays_at_zero() -> None:
    net = explorer(soft=True)
    net.goals = Goals()
    for result in net.run(50):
        assert result.activation.tolist() == [0.0, 0.0, 0.0] and result.selected is None


def test_ties_go_to_the_first_declared_behavior() -> None:
    twins = [Behavior(n, ["p"], [], ["g"], []) for n in ("FIRST", "SECOND")]
    net = BehaviorNetwork(twins, Parameters(theta=0.01), state=["p"], goals=Goals(["g"]))
    assert net.step().selected == "FIRST"


def test_the_network_changes_and_recompiles() -> None:
    net = explorer(soft=True)
    net.set_state(["not_hungry"])
    net.run(2)
    net.add_behavior(Behavior("REST", ["not_hungry"], [], ["rested"], []))
    result = net.step()
    assert result.names[-1] == "REST" and result.terms.previous[-1] == 0.0
    net.remove_behavior("FORAGE")
    assert net.step().names == ("EXPLORE", "EAT", "REST")
    with pytest.raises(ValidationError, match="duplicate behavior name 'REST'"):
        net.add_behavior(Behavior("REST"))


def test_reset_and_state_helpers() -> None:
    net = explorer(soft=True)
    net.set_state(["hungry"])
    assert net.executable("FORAGE") and not net.executable("EAT")
    assert net.missing_preconditions("EAT") == ["foundFood"]
    net.run(4)
    net.reset()
    assert net.step_count == 0 and net.theta_now == 1.0 and set(net.activations.values()) == {0.0}


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"gamma": 0.0}, "gamma must be a finite number > 0"),
        ({"phi": -1}, "phi must be a finite number >= 0"),
        ({"pi": float("nan")}, "pi must be a finite number > 0"),
        ({"theta": "1"}, "theta must be a finite number >= 0"),
        ({"soft": 1}, "soft must be true or false"),
    ],
)
def test_bad_parameters_are_named(kwargs: dict[str, object], message: str) -> None:
    with pytest.raises(ValidationError, match=message):
        Parameters(**kwargs)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"name": ""}, "a name must be a non-empty string"),
        (
            {"name": "X", "add": "p"},
            "behavior 'X': field 'add' must be a list of proposition names",
        ),
        ({"name": "X", "delete": ["p", "p"]}, "field 'delete' lists 'p' twice"),
        ({"name": "X", "preconditions": [""]}, "must hold non-empty proposition names"),
        (
            {"name": "X", "preconditions": ["p"], "soft_preconditions": ["p"]},
            "both preconditions and soft",
        ),
        ({"name": "X", "add": ["p"], "delete": ["p"]}, "both added and deleted"),
    ],
)
def test_bad_behaviors_are_named(kwargs: dict[str, object], message: str) -> None:
    with pytest.raises(ValidationError, match=message):
        Behavior(**kwargs)  # type: ignore[arg-type]


def test_step_results_speak_json() -> None:
    net = explorer(soft=True, theta=0.3)
    net.set_state(["foundFood", "not_hungry"])
    net.step()
    assert net.step().to_json() == {
        "step": 1,
        "activation": {"EXPLORE": pytest.approx(0.21), "FORAGE": pytest.approx(0.525), "EAT": 0.0},
        "theta": 0.3,
        "selected": "EAT",
        "selected_activation": pytest.approx(0.3825),
        "state": ["foundFood", "not_hungry"],
    }


# -- Every link joins two distinct behaviors ------------------------------------------------
# Hand-computed with φ = 0.1, γ = 0.2, δ = 0.05, π = 10, θ = 5: θ_now stays above every
# activation, so nothing is selected and each step only adds.
SELF_LINK_PARAMETERS = Parameters(phi=0.1, gamma=0.2, delta=0.05, pi=10, theta=5)


def _activations(net: BehaviorNetwork, name: str, steps: int) -> list[float]:
    return [net.step().activation_of(name) for _ in range(steps)]


def test_a_behavior_that_adds_its_own_missing_precondition_does_not_feed_itself() -> None:
    # grab needs h and adds h and g; g is a goal. goals(grab) = γ / |A(g)| / |a_grab|
    # = 0.2 / 1 / 2 = 0.1 a step. A backward self-link would add α / |A(h)| / |a_grab| = α / 2
    # more (0.1, 0.25, 0.475, 0.8125); there is none.
    net = BehaviorNetwork(
        [Behavior("grab", ["h"], [], ["h", "g"]), Behavior("other", ["x"], [], ["y"])],
        SELF_LINK_PARAMETERS,
        goals=Goals(permanent=["g"]),
    )
    assert _activations(net, "grab", 4) == pytest.approx([0.1, 0.2, 0.3, 0.4], abs=1e-15)
    assert net.links.bw_x.size == 0 and net.links.fw_x.size == 0


def test_a_behavior_that_adds_its_own_soft_precondition_does_not_feed_itself_forward() -> None:
    # warm (executable: p is true) adds its soft precondition q, a goal. state(warm) =
    # φ / |M(p)| / (|c| + |s|) = 0.1 / 1 / 2 = 0.05; goals(warm) = 0.2 / 1 / 1 = 0.2: 0.25 a
    # step. A forward self-link would add α (φ/γ) / |M(q)| / 2 = α / 4 more.
    net = BehaviorNetwork(
        [Behavior("warm", ["p"], ["q"], ["q"]), Behavior("other", ["z"])],
        SELF_LINK_PARAMETERS,
        state=["p"],
        goals=Goals(permanent=["q"]),
    )
    assert _activations(net, "warm", 4) == pytest.approx([0.25, 0.5, 0.75, 1.0], abs=1e-15)


def test_a_behavior_that_deletes_its_own_precondition_takes_nothing_from_itself() -> None:
    # eat needs food and deletes it: state(eat) = 0.1 / 1 / 1 = 0.1 a step. Taking from
    # itself would remove α (δ/γ) / |U(food)| / |d| = α / 4 each step.
    net = BehaviorNetwork(
        [Behavior("eat", ["food"], ["full"], [], ["food", "full"]), Behavior("idle", ["z"])],
        SELF_LINK_PARAMETERS,
        state=["food", "full"],
    )
    # state(eat) = 0.1 / |M| / (|c| + |s|) for food and full: 2 · 0.1 / 1 / 2 = 0.1
    assert _activations(net, "eat", 3) == pytest.approx([0.1, 0.2, 0.3], abs=1e-15)
    assert net.links.tk_pair.size == 0


def test_links_between_distinct_behaviors_still_flow_in_both_directions() -> None:
    # Two copies of grab: each adds the other's missing precondition h, so each spreads
    # backward to the other: α' = α + 0.05 + α / |A(h)| / |a| = α + 0.05 + α / 4 (goals: g is
    # added by both, γ / 2 / 2 = 0.05). Steps: 0.05, 0.1125, 0.190625.
    net = BehaviorNetwork(
        [Behavior("grab1", ["h"], [], ["h", "g"]), Behavior("grab2", ["h"], [], ["h", "g"])],
        SELF_LINK_PARAMETERS,
        goals=Goals(permanent=["g"]),
    )
    assert _activations(net, "grab1", 3) == pytest.approx([0.05, 0.1125, 0.190625], abs=1e-15)
    assert sorted(zip(net.links.bw_x.tolist(), net.links.bw_y.tolist(), strict=True)) == [
        (0, 1),
        (1, 0),
    ]


def test_explain_shows_no_energy_from_the_behavior_itself() -> None:
    net = BehaviorNetwork(
        [Behavior("grab", ["h"], [], ["h", "g"]), Behavior("other", ["x"], [], ["y"])],
        SELF_LINK_PARAMETERS,
        goals=Goals(permanent=["g"]),
    )
    results = net.run(3)
    text = explain(net, results[2], "grab").text()
    assert "from grab" not in text and "+ backward" in text
    assert explain(net, results[2], "grab").terms["backward"] == 0.0


# -- The take rule's comparison is made to within rounding ------------------------------------


def test_equal_activations_that_differ_in_the_last_digit_still_conflict() -> None:
    # b0 (pre p0, p1; soft p2, p3; del p0, p1), b1 (empty), b2 (pre p3, p1; soft p4, p5;
    # del p0), everything true, φ=0.1, γ=0.01, δ=0.02, π=0.05, θ=1.
    # state(b0) = φ/4 · (1/|M(p0)| + 1/|M(p1)| + 1/|M(p2)| + 1/|M(p3)|) = 0.025 · (1 + ½ + 1 + ½)
    # = 0.075, state(b2) = 0.025 · (½ + ½ + 1 + 1) = 0.075: equal in exact arithmetic, though the
    # engine's sums differ in the last bit. From step 1 each takes from the other
    # min(α (δ/γ) / |U(j)| / |d|, α) = 0.075 (b0 → b2 through p0: 0.075 · 2 / 2 / 1; b2 → b0
    # through p1: 0.075 · 2 / 1 / 2): neither is spared, and 0.075 + 0.075 − 0.075 = 0.075.
    behaviors = [
        Behavior("b0", ["p0", "p1"], ["p2", "p3"], [], ["p0", "p1"]),
        Behavior("b1"),
        Behavior("b2", ["p3", "p1"], ["p4", "p5"], [], ["p0"]),
    ]
    parameters = Parameters(phi=0.1, gamma=0.01, delta=0.02, pi=0.05, theta=1.0)
    everything = {f"p{i}" for i in range(6)}
    net = BehaviorNetwork(behaviors, parameters, state=everything)
    reference = ReferenceNetwork(behaviors, parameters)
    for _ in range(4):
        ours = net.step()
        theirs = reference.step(everything, set(), set(), set())
        assert ours.activations() == pytest.approx({"b0": 0.075, "b1": 0.0, "b2": 0.075}, abs=1e-15)
        assert theirs.activation == pytest.approx(ours.activations(), abs=1e-15)
        assert ours.terms.take.tolist() == pytest.approx(
            [0.0, 0.0, 0.0] if ours.step == 0 else [0.075, 0.0, 0.075], abs=1e-15
        )


def test_weaker_counts_values_within_the_tolerance_as_equal() -> None:
    assert not weaker(0.075, 0.07500000000000001)
    assert weaker(0.07, 0.075)
    assert not weaker(1e6, 1e6 * (1 + 1e-13))
    assert weaker(1e6, 1e6 * (1 + 1e-11))
    assert weaker(np.asarray([0.07, 0.075]), np.asarray([0.075, 0.07500000000000001])).tolist() == [
        True,
        False,
    ]


def test_activations_that_overflow_stop_the_run_with_a_clear_error() -> None:
    net = BehaviorNetwork(
        [Behavior("a", ["x"], [], ["g"]), Behavior("b", ["g"], [], ["h"])],
        Parameters(phi=1e6, gamma=1e-300, pi=1e6, theta=1e6),
        state=["x"],
        goals=Goals(permanent=["h"]),
    )
    net.set_activation("a", 1e300)
    with pytest.raises(StateError, match=r"activations overflowed at step 0 \(parameters φ=1e\+06"):
        net.step()


def test_a_recorder_keeps_only_the_recent_steps() -> None:
    recorder = Recorder(explorer(soft=True), keep=4)
    recorder.run(10)
    assert [r.step for r in recorder.results] == [6, 7, 8, 9]
    assert recorder.activations().shape == (4, len(recorder.names))
    with pytest.raises(ValidationError, match=r"step 2 was not recorded; recorded: 6\.\.9"):
        recorder.explain(2, recorder.names[0])


def test_a_following_recorder_keeps_every_step_whoever_runs_it() -> None:
    net = explorer(soft=True)
    heard: list[int] = []
    net.events.subscribe(lambda e: heard.append(e.step or 0), kinds=[NetworkStepped])
    following = Recorder(net, follow=True)
    manual = [net.step() for _ in range(3)]  # stepped by hand, not through the recorder
    following.step()
    following.close()
    net.step()  # after close, no longer kept
    assert [r.step for r in following.results] == [0, 1, 2, 3] == heard[:4]
    assert list(following.results)[:3] == manual and heard == [0, 1, 2, 3, 4]
