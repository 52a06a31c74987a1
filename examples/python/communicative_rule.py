"""The robots' part of Algorithm 2 (§5.1, part B: communicative blocks) written in Python.

    import swarmbuild, communicative_rule
    w = swarmbuild.World(square=21, robots=10, seed=3, algorithm="communicative",
                         controller=communicative_rule.rule)
    w = swarmbuild.World(square=21, robots=10, seed=3, algorithm="communicative",
                         controller=communicative_rule.rule_batch, batched=True)

Either gives exactly the run of the built-in algorithm "communicative" during construction
(tests/python/test_rules.py). Before each turn the robot asks the blocks it touches, as
Algorithm 2's robots do (the blocks' part A stays theirs): a block that refuses at once settles
it and the others are not asked ('unasked'); otherwise each says 'yes', 'no' or 'wait' (its row
is being consulted). The rule: attach when every block says yes, wait while one consults its
row, follow the perimeter otherwise.
"""
import numpy as np

import swarmbuild
from swarmbuild import Action, Answer


@swarmbuild.rule(name="communicative_rule", senses=("blocks", "answers"))
def rule(view):
    """One robot's turn."""
    if view.switch_role:  # a repair asks for removers (§7.2): leave, put the block down, come back
        return "leave_to_remove"
    said = view.answers.values()
    if not view.answers or any(a in ("no", "unasked") for a in said):
        return "follow"
    return "wait" if "wait" in said else "attach"


@swarmbuild.rule(name="communicative_rule", senses=("blocks", "answers"))
def rule_batch(views):
    """Every deciding robot's turn at once."""
    a = views.answers  # (n, 4): east, north, west, south
    refused = ((a == Answer.NO) | (a == Answer.UNASKED)).any(axis=1) | ~(a != Answer.NONE).any(axis=1)
    waiting = (a == Answer.WAIT).any(axis=1)
    act = np.where(refused, Action.FOLLOW, np.where(waiting, Action.WAIT, Action.ATTACH))
    return np.where(views.switch_role, Action.LEAVE_TO_REMOVE, act)
