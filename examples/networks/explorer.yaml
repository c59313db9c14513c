# The explorer of the thesis' Table 4.2: hungry is a soft precondition of EAT,
# so the agent can eat food it finds before it gets hungry.
name: explorer (Table 4.2, spBN)
parameters: {phi: 0.1, gamma: 0.01, delta: 0.02, pi: 0.5, theta: 0.3, soft: true}
behaviors:
  - {name: EXPLORE, preconditions: [not_hungry], add: [exploring, hungry], delete: [not_hungry]}
  - {name: FORAGE, preconditions: [hungry], add: [foundFood], delete: [exploring]}
  - {name: EAT, preconditions: [foundFood], soft_preconditions: [hungry], add: [not_hungry], delete: [hungry]}
state: [not_hungry]
goals: {permanent: [exploring, not_hungry], once_only: [], protected: []}
timeline:
  - {step: 5, set: [foundFood]}
  - {step: 12, set: [hungry], unset: [not_hungry, foundFood]}
