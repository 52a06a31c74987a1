"""Algorithm 1 (§4.1, inert blocks) written in Python, in both forms a rule may take.

    import swarmbuild, inert_rule
    w = swarmbuild.World(square=21, robots=10, seed=3, algorithm="inert", controller=inert_rule.rule)
    w = swarmbuild.World(square=21, robots=10, seed=3, algorithm="inert",
                         controller=inert_rule.rule_batch, batched=True)

Either gives exactly the run of the built-in algorithm "inert" (the same steps, the same
structure, the same robot-steps; tests/python/test_rules.py checks it). The rule: at each new
perimeter cell, attach at a right corner (a block on the left and one ahead), or at a left
corner (a block on the left, none ahead, none ahead-left) when the robot passed a left corner
before; forget that corner when a robot within two cells attaches (§4.1's signal); never attach
outside the fence of a finite target (the cells the robot senses as outside it). It runs with
the default inert_fence rule, "passed": a left corner outside the fence still counts as passed.
"""
import numpy as np

import swarmbuild

# the robot's memory: the left-corner flag, and one more than its perimeter moves when it last
# applied the corner rule (once per cell: waiting there does not apply it again)
MEMORY = {"passed_left_corner": np.bool_, "evaluated_at": np.int64}

# headings 0 east, 1 north, 2 west, 3 south; a 3x3 view's cell (ox, oy) is blocks[1 - oy, 1 + ox]
DX = (1, 0, -1, 0)
DY = (0, 1, 0, -1)
HEADING = {"east": 0, "north": 1, "west": 2, "south": 3}


def _cell(ox, oy):
    """Flat index of offset (ox, oy) in a 3x3 view (north row first, west column first)."""
    return 3 * (1 - oy) + (1 + ox)


HERE_BIT = 1 << _cell(0, 0)


def corner(h, blocks):
    """The corner at a robot's cell heading h along the wall (the structure on its left): "right"
    (blocks on the left and ahead), "left" (a block on the left, none ahead nor ahead-left: the
    wall ends here) or None. `blocks`: the 3x3 bool view, or its 9 bits."""
    def block(ox, oy):
        i = _cell(ox, oy)
        return bool(blocks >> i & 1) if isinstance(blocks, int) else bool(blocks.reshape(9)[i])

    left = (h + 1) % 4
    if not block(DX[left], DY[left]):
        return None
    if block(DX[h], DY[h]):
        return "right"
    if not block(DX[h] + DX[left], DY[h] + DY[left]):
        return "left"
    return None


@swarmbuild.rule(name="inert_rule", memory=MEMORY, senses=("blocks", "fence"))
def rule(view):
    """One robot's turn."""
    memory = view.memory
    if view.signalled:
        memory.passed_left_corner = False
    if memory.evaluated_at == view.moves + 1:
        return "follow"
    memory.evaluated_at = view.moves + 1
    c = corner(HEADING[view.heading], view.blocks)
    outside = view.fenced[1, 1]
    if not outside and (c == "right" or (c == "left" and memory.passed_left_corner)):
        return "attach"
    if c == "left":
        memory.passed_left_corner = True
    return "follow"


# the corner at every heading and every set of blocks around the robot, worked out once by
# corner() above, so that a whole step's robots find theirs in one lookup
NONE, LEFT_CORNER, RIGHT_CORNER = 0, 1, 2
CORNERS = np.array([[{None: NONE, "left": LEFT_CORNER, "right": RIGHT_CORNER}[corner(h, bits)]
                     for bits in range(512)] for h in range(4)], dtype=np.int8)


@swarmbuild.rule(name="inert_rule", memory=MEMORY, senses=("blocks", "fence"))
def rule_batch(views):
    """Every deciding robot's turn at once: the same rule on numpy arrays."""
    memory = views.memory
    passed = memory["passed_left_corner"] & ~views.signalled
    here = views.moves + 1
    fresh = memory["evaluated_at"] != here
    memory["evaluated_at"] = here
    c = CORNERS[views.heading, views.block_bits]
    left = fresh & (c == LEFT_CORNER)
    attach = fresh & ((views.fence_bits & HERE_BIT) == 0) & ((c == RIGHT_CORNER) | (left & passed))
    memory["passed_left_corner"] = passed | (left & ~attach)
    return attach  # True: attach, False: follow
