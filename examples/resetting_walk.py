"""The resetting walk: a tree forgets a context it has not learned instead of keeping it.

A tree that knows "X after A under 1 is R" and holds no Z: in ``1 A Z B X`` both walks ignore
Z (no node holds it: the root answers, I). Then B, which A has no child for: under the
published walk the walk stays at A, so it answers X with R, which is wrong; under the resetting
walk A moves on as an end node would, back to '1', and X is answered L. Then the on-line agent
learns the standard 1-2-AX task (with C and Z) from seed 0 with each walk, until
1,000 consecutive correct greedy answers.

Needs the extra ``gym``: ``pip install 'triune[gym]'``.
"""

from __future__ import annotations

from triune.baselines import run_glas
from triune.envs import STIMULI
from triune.glas import PUBLISHED, RESETTING, SolutionTree, walk

ACTIONS = ("I", "L", "R")
U, ONE, TWO, A, B, X, Y, C, Z = range(9)

# root; '1' and '2' (start nodes); A under '1' with its child X (R); B under '2'
tree = SolutionTree(
    parents=[0, 1, 1, 2, 4, 3],
    stimuli=[U, ONE, TWO, A, X, B],
    actions=[0, 1, 1, 1, 2, 1],
)
stimuli = [ONE, A, Z, B, X]
print("stimuli  ", " ".join(STIMULI[s] for s in stimuli))
walks = (PUBLISHED, RESETTING)
for profile in walks:
    answers = walk(tree, stimuli, profile).actions
    print(f"{profile.name:<10}", " ".join(ACTIONS[a] for a in answers))

for profile in walks:
    result = run_glas(0, 3000, "strong", profile=profile)
    print(
        f"{profile}: 1,000 correct in a row after {result.loops_to_criterion} outer loops, "
        f"with a tree of {result.nodes} nodes"
    )
