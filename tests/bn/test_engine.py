"""The engine against steps computed by hand from SPEC section 3.

Parameters throughout: φ = 0.1, γ = 0.01, δ = 0.02 (the thesis' values), π = 0.5,
so φ/γ = 10 and δ/γ = 2.
"""

from __future__ import annotations

import pytest

from triune.bn import Behavior, BehaviorNetwork, Goals, Parameters
from triune.errors import ValidationError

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
        Parameters(theta=theta, soft=soft),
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
    maes = BehaviorNetwork(behaviors, Parameters(soft=False), state=["hungry"]).step()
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
