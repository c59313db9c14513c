# The forager CST's own tests use (br.unicamp.cst.behavior.bn, TestBehavior), in the mode
# that steps as CST's Java does: CST's defaults (φ 0.05, γ 0.2, δ 0.05, θ 1), its δ/γ on
# every spreading link, its update α' = raw·(1 − α)/max + α, goal energy for true goals.
name: forager (CST's TestBehavior)
mode: cst
behaviors:
  - {name: EXPLORE, preconditions: [NOT_hungry], add: [exploring, hungry], delete: [NOT_hungry]}
  - {name: EAT, preconditions: [hungry, foundFood], add: [NOT_hungry], delete: [hungry]}
  - {name: FORAGE, preconditions: [hungry], add: [foundFood], delete: [exploring]}
state: [hungry, foundFood, exploring]
goals: {permanent: [NOT_hungry, exploring]}
timeline:
  - {step: 6, set: [NOT_hungry], unset: [hungry, foundFood]}
