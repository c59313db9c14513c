# A network with mistakes that load: triune bn check examples/networks/typos.yaml lists them.
name: typos
behaviors:
  - name: SEARCH
    add: [foundFood]
    delete: [bored]
  - name: EAT
    preconditions: [foodfound]      # a typo: SEARCH adds foundFood
    add: [full]
    delete: [foundFood]
  - name: IDLE                      # no effects
state: [bored]
goals: {permanent: [ful]}           # a typo: EAT adds full
