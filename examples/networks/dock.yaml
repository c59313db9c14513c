# A cleaning robot that must dock to charge and charge to clean. Without --simulate nothing
# applies what it selects, so it selects GO_DOCK again and again; with it, the world does:
#   triune bn run examples/networks/dock.yaml --steps 40 --simulate --seed 1
version: 1
name: dock
behaviors:
  - name: CLEAN
    preconditions: [charged]
    add: [clean]
    delete: [charged]
  - name: CHARGE
    preconditions: [docked]
    add: [charged]
    delete: [docked]
    world: {delay: 2}            # charging takes two more steps
  - name: GO_DOCK
    add: [docked]
    delete: [clean]
    world: {success: 0.7}        # the dock is missed three times in ten
goals: {permanent: [clean]}
