# The stub of the swarmbuild module, made from the module by `python3 -m swarmbuild._stubs -o FILE`
# (python/swarmbuild/_stubs.py); tests/python/test_introspection.py checks it is current.

"""swarmbuild from Python: robot swarms building structures (Werfel, Bar-Yam & Nagpal 2005).

    import swarmbuild
    summary = swarmbuild.run(square=21, robots=10, seed=1)     # the dict `run --json` writes
    w = swarmbuild.World(square=21, robots=10)                # stepped from Python
    rows = swarmbuild.sweep({"runs": 2, "target": {"square": 9}, "grid": {"robots": [1, 5]}})
    swarmbuild.load_plugin("build/hesitant.so")               # a plug-in's algorithms (docs/plugins.md)

See docs/python.md.
"""

import enum
import os
import typing

import numpy

from typing import Any

__all__ = ['Action', 'Answer', 'HEADINGS', 'OFF_GRID', 'PHASES', 'Replay', 'SIDE_STATES', 'View', 'Views', 'World', '__version__', 'algorithms', 'check_shape', 'disassemble', 'load_plugin', 'parameters', 'rule', 'run', 'sweep']


class Action(enum.IntEnum):
    """What a robot at the perimeter does this turn; a rule returns one (or its name, 'attach').
    """
    FOLLOW = 0
    ATTACH = 1
    WAIT = 2
    LEAVE = 3
    LEAVE_TO_REMOVE = 4


class Answer(enum.IntEnum):
    """A block's answer in Views.answers (one column a side: east, north, west, south).
    """
    NONE = 0
    YES = 1
    NO = 2
    WAIT = 3
    UNASKED = 4


HEADINGS: tuple


OFF_GRID: int


PHASES: tuple


class Replay:
    """The browser replay of a World's run so far (World.show()): `html` embeds it in an iframe (a notebook shows it), `page` is the self-contained page `swarmbuild run --html` writes
    """
    def __repr__(self) -> str:
        ...
    def _repr_html_(self) -> str:
        ...
    @property
    def html(self) -> str:
        """an <iframe srcdoc=...> holding the page, for any HTML document
        """
    @property
    def page(self) -> str:
        """the replay page itself
        """


SIDE_STATES: tuple


class View:
    """What a robot at the perimeter, holding a block, senses: the argument of a World's controller (docs/python.md)
    """
    def __repr__(self) -> str:
        ...
    @property
    def answers(self) -> dict:
        """blocks that keep side states (communicative) only: {side: 'yes' | 'no' | 'wait' | 'unasked'} for each block it touches (east, north, west, south); empty for blocks that say nothing
        """
    @property
    def at_structure(self) -> bool:
        """a block lies on one of its four sides
        """
    @property
    def attachable(self) -> bool:
        """its cell is to be built and Fig. 2 allows a block there now (two adjacent sides free)
        """
    @property
    def blocks(self) -> numpy.ndarray:
        """3x3 numpy bool array of blocks around it, north row first, west column first
        """
    @property
    def carrying(self) -> bool:
        """it holds a block
        """
    @property
    def cell(self) -> tuple:
        """its cell, (x, y), the marker at (0, 0)
        """
    @property
    def fenced(self) -> numpy.ndarray:
        """3x3 numpy bool array of the cells outside the target, for an algorithm whose robots sense its edge (inert on a finite target); all False otherwise
        """
    @property
    def heading(self) -> str:
        """the way it faces along the perimeter, the structure on its left: 'east', 'north', 'west' or 'south'
        """
    @property
    def id(self) -> int:
        """the robot's number, 0 to robots - 1
        """
    @property
    def memory(self) -> Any:
        """the robot's own memory, kept between its turns and reset when it sets out again: a dict, or a numpy record of the fields swarmbuild.rule(memory=...) declares
        """
    @property
    def moves(self) -> int:
        """cells it has moved along the perimeter since it reached the structure on this trip
        """
    @property
    def params(self) -> dict:
        """the rule's parameters in this run, {key: value} (swarmbuild.rule(params=...))
        """
    @property
    def random(self) -> float:
        """a number in [0, 1) of the run's seed, the robot and the step: the same in both forms of a rule
        """
    @property
    def robots(self) -> numpy.ndarray:
        """3x3 numpy bool array of other robots (and caches) around it
        """
    @property
    def signalled(self) -> bool:
        """§4.1's signal reached it since its last turn: a robot within two cells attached, or is attaching
        """
    @property
    def step(self) -> int:
        """the step it decides in
        """
    @property
    def switch_role(self) -> bool:
        """blocks that keep side states only: a repair (or a reuse's clearing) asks this builder to switch roles (§7.2): Algorithm 2's robots return 'leave_to_remove' then, and the blocks were not asked
        """
    @property
    def x(self) -> int:
        """its cell's x (east)
        """
    @property
    def y(self) -> int:
        """its cell's y (north)
        """


class Views:
    """What the robots deciding in a step sense, one row each, as numpy arrays: the argument of a
    batched controller (World(..., controller=f, batched=True)). Arrays of length len(views):
    id, x, y, heading (0 east, 1 north, 2 west, 3 south), moves (cells moved along the perimeter
    this trip), carrying, at_structure, attachable, signalled (§4.1's signal reached it since its
    last turn), switch_role (blocks that keep side states: a repair asks it to switch roles), random (a number in [0, 1) of the seed, the robot and the step), block_bits (the
    3x3 view's blocks as 9 bits, bit 3 * (1 - oy) + (1 + ox) for offset (ox, oy)), robot_bits and
    fence_bits (if the rule senses "robots" and "fence"), answers ((n, 4) swarmbuild.Answer codes,
    east, north, west, south, for blocks that keep side states); blocks, robots and fenced as
    (n, 3, 3) bool arrays made from the bits on first use; step, the step; memory, a structured
    array of the declared fields (written back after the call; None without fields); params,
    {key: value}. The rule returns one action a robot: swarmbuild.Action codes, their names, or
    booleans (True: attach, False: follow).
    """
    def __init__(self, **arrays) -> None:
        ...
    def __len__(self) -> Any:
        ...
    def __repr__(self) -> Any:
        ...
    @property
    def blocks(self) -> Any:
        ...
    @property
    def fenced(self) -> Any:
        ...
    @property
    def robots(self) -> Any:
        ...


class World:
    """A run stepped from Python: w = World(square=21, robots=10), then w.step(n).

    The same steps, stop conditions and summary as run(), however the steps are split; Ctrl-C
    inside step() stops it between two steps (docs/python.md, "Interrupts").

    Keywords (each optional; a keyword given as None is not given)
    --------------------------------------------------------------
    square : int | None = None
        An N x N square target, marker at its centre (fenced square for inert blocks)
    blocks : int | None = None
        Unbounded growth until N blocks (marker included) are placed
    shape : Any = None
        The target: a shape file (text grid, rectangles or PNG; docs/shape-files.md), a text grid, a
        list of (x, y) cells or a (k, 2) array
    marker : Any = None
        The marker's cell (x, y) of a shape given as cells or a grid without one
    params : dict[str, Any] | None = None
        An algorithm's own parameters by full name, like {"hesitant.p": 0.5} (swarmbuild algorithms;
        docs/plugins.md)
    algorithm : str = 'communicative'
        Construction algorithm, by name: communicative (Algorithm 2), inert (Algorithm 1) or another
        registered one (swarmbuild algorithms)
    robots : int = 10
        Number of robots [1..100000, robots]
    seed : int = 1
        Random seed: a run is a pure function of its parameters [0..18446744073709551615]
    max_steps : int = 0
        Stop unfinished after this many steps; 0 picks a generous bound from the target size
        [0..1000000000000, steps]
    message_delay : int = 1
        Steps a block-to-block message takes per hop; 0 delivers at once (§5.1, finite speed)
        [0..100000, steps per hop]
    attach_time : int = 1
        A: steps a robot spends attaching a block (§6) [1..100000, steps]
    pickup_time : int = 1
        Steps a robot spends picking a block up at a cache [0..100000, steps]
    entry_radius : float = 0.0
        Radius of the circle robots enter from (§6.1); 0 puts it entry_margin cells beyond the
        target [0..100000, cells]
    entry_margin : int = 4
        Cells between the target's extent and the entry circle when entry_radius is 0 [0..100000,
        cells]
    caches : int = 0
        K caches placed at random in the workspace (§3); 0: robots enter from the circle holding a
        block (L = 0) [0..10000, caches]
    give_up_steps : float = 50.0
        Gridlock give-up (§4.1): a robot unable to move for k steps leaves with probability min(1,
        k/this) each step; 0 never gives up [0..1000000000000, steps]
    stall_steps : int = 12000
        Report the run stuck after this many steps without an attachment, not counting steps with a
        message in flight (§6.2 used 12000), or 4 x the entry radius if longer [1..1000000000000,
        steps]
    literal_rules : bool = False
        Communicative blocks exactly as the paper states them: whole rows, across cells outside the
        target (fails on many compound shapes; docs/decisions/0002)
    lose_robots : str = ''
        At step T a fraction F of the robots leave for good, with any block they carry (§8;
        docs/faults.md); empty: never [F@T]
    freeze_robots : str = ''
        At step T a fraction F of the robots stop where they are for good, as obstacles (§8); empty:
        never [F@T]
    robot_failure_rate : float = 0.0
        Each working robot fails for good with this probability a step, stopping where it is as an
        obstacle (§8) [0..1, per robot-step]
    message_loss : float = 0.0
        Each block-to-block transmission (message or acknowledgement) is lost with this probability;
        links acknowledge and retransmit (docs/faults.md) [0..0.9]
    message_jitter : int = 0
        Each block-to-block transmission takes up to this many extra steps (uniform), so messages
        can overtake each other; links deliver in order [0..100000, steps]
    replace : str = ''
        Error correction (§7.2; docs/repair.md): at step T the block at lattice cell (X, Y) is found
        faulty and replaced; if none is there yet, the block that lands there later is; repeatable
        (or joined with ';') [X,Y@T]
    repair_removers : float = 0.5
        During a repair, the share of robots setting out for the structure that come empty-handed to
        take the quadrant away (§7.2) [0..1]
    approach_path : str = 'line'
        How a robot moves toward the marker's signal (the paper does not say; docs/reproduce.md):
        line (a digital straight line), axis_first (along x, then y), larger_first (the larger
        coordinate difference first) or random_manhattan (a random axis that reduces the distance,
        each move)
    give_up_rule : str = 'linear'
        How a blocked robot gives up (§4.1; docs/reproduce.md): linear (probability min(1,
        k/give_up_steps) a step), fixed (after give_up_steps steps blocked) or ahead_blocked (as
        linear, counting only steps in which the robot in the way is blocked too)
    inert_fence : str = 'passed'
        Algorithm 1 on a fenced target: a left corner outside the fence counts as passed (passed) or
        is ignored (ignored; docs/reproduce.md)
    block_failure_rate : float = 0.0
        Each attached block but the marker stops answering with this probability a step; its
        neighbours find out and it is replaced by error correction (§7.2, §8; docs/faults.md) [0..1,
        per block-step]
    reenter : str = 'new_point'
        Where a robot that gave up (§4.1) comes back in: new_point (a fresh uniformly random point
        of the entry circle) or same_point (the point of the circle it last entered from;
        docs/reproduce.md)
    update_order : str = 'sequential_random'
        How robots act within a step (docs/decisions/0001): sequential_random (one at a time in a
        fresh random order, each seeing what those before it did) or synchronous (all decide from
        the step's starting state; a random winner takes a contested cell, the others wait; blocks
        appear at the step's end; docs/reproduce.md)
    then_shape : str = ''
        Reuse (docs/reuse.md): from step T the target is the shape in FILE (same marker); the blocks
        it does not keep are taken away and it is built; repeatable (or joined with ';'), taken in
        step order [FILE@T]
    controller : Any = None
        A robot rule in Python: a function of a View returning an action (docs/python.md); runs as
        algorithm python or python_communicative
    batched : bool = False
        The controller takes every robot that decides this step at once (arrays of their views) and
        returns their actions as an array
    series_every : int = 1
        A row of series() every K steps (and at step 0 and the last step)
    reporters : dict[str, Any] | None = None
        Per-step columns of your own for series(): {"name": f}, f(world) giving a number
    record : bool = True
        Keep what the pictures, the trace and the replay of the run need as it runs (False: less
        memory, and no save_* but the current picture)
    disassemble : bool = False
        Take the completed target structure apart instead of building it (§7.1)
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(
        self,
        *,
        square: int | None = None,
        blocks: int | None = None,
        shape: Any = None,
        marker: Any = None,
        params: dict[str, Any] | None = None,
        algorithm: str = 'communicative',
        robots: int = 10,
        seed: int = 1,
        max_steps: int = 0,
        message_delay: int = 1,
        attach_time: int = 1,
        pickup_time: int = 1,
        entry_radius: float = 0.0,
        entry_margin: int = 4,
        caches: int = 0,
        give_up_steps: float = 50.0,
        stall_steps: int = 12000,
        literal_rules: bool = False,
        lose_robots: str = '',
        freeze_robots: str = '',
        robot_failure_rate: float = 0.0,
        message_loss: float = 0.0,
        message_jitter: int = 0,
        replace: str = '',
        repair_removers: float = 0.5,
        approach_path: str = 'line',
        give_up_rule: str = 'linear',
        inert_fence: str = 'passed',
        block_failure_rate: float = 0.0,
        reenter: str = 'new_point',
        update_order: str = 'sequential_random',
        then_shape: str = '',
        controller: Any = None,
        batched: bool = False,
        series_every: int = 1,
        reporters: dict[str, Any] | None = None,
        record: bool = True,
        disassemble: bool = False,
    ) -> None:
        """Builds the world; see help(World) for every keyword.
        """
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def _repr_html_(self) -> str:
        """the current state as a small inline PNG (a notebook shows it)
        """
    def blocks(self) -> numpy.ndarray:
        """the structure's cells, numpy int64 array (k, 2): x east, y north, the marker at (0, 0), in placement order
        """
    @property
    def completed(self) -> bool:
        """the structure holds every block of the target
        """
    @property
    def ended(self) -> bool:
        """completed, stuck, at max_steps, or stopped
        """
    def robots(self) -> numpy.ndarray:
        """numpy structured array, one record per robot: id, x, y (OFF_GRID off the grid), heading (int8, HEADINGS[code]), phase (a name of PHASES), carrying, on_grid
        """
    def save_html(self, path: Any, *, side_states: Any = False) -> None:
        """Writes the browser replay of the run so far, as `swarmbuild run --html PATH [--side-states]` writes it
        """
    def save_panel(
        self,
        path: Any,
        *,
        every: Any = None,
        panel_columns: Any = None,
        panel_max: Any = None,
        side_states: Any = False,
        cell_px: Any = None,
    ) -> None:
        """Writes one contact sheet of the snapshots (PATH.png or PATH.svg, like Figs. 5 and 7), as `swarmbuild run --panel PATH` does
        """
    def save_snapshots(
        self,
        folder: Any,
        *,
        every: Any = None,
        svg: Any = False,
        side_states: Any = False,
        cell_px: Any = None,
    ) -> None:
        """Writes PNG (and with svg=True SVG) snapshots every `every` steps (None: about 12) and at the end into `folder`, as `swarmbuild run --snapshots FOLDER` does
        """
    def save_trace(self, path: Any) -> None:
        """Writes the run's compact trace so far, as `swarmbuild run --trace PATH` writes it (`swarmbuild replay` draws it, whatever rule ran)
        """
    def save_video(
        self,
        path: Any,
        *,
        video_fps: Any = None,
        video_every: Any = None,
        side_states: Any = False,
        cell_px: Any = None,
    ) -> None:
        """Encodes a video of the run so far (PATH.mp4, .mkv, .mov or .webm) with ffmpeg, as `swarmbuild run --video PATH` does
        """
    def series(self, *, as_frame: Any = False) -> Any:
        """per-step data so far: {column: numpy array}, a row at step 0, every series_every steps and at the last step, a column per reporter; as_frame=True: a pandas DataFrame
        """
    def show(self, *, side_states: Any = False) -> Replay:
        """the browser replay of the run so far (`swarmbuild run --html`'s page), embedded: a notebook shows it; .html is its HTML text, .page the page
        """
    def side_states(self) -> numpy.ndarray:
        """communicative blocks: numpy structured array x, y, east, north, west, south (names of SIDE_STATES), in blocks()'s order; ValueError for blocks that keep none
        """
    def step(self, n: Any = 1) -> bool:
        """Advances by up to n steps (fewer when the run ends); returns True once it has ended
        """
    @property
    def steps(self) -> int:
        """steps simulated
        """
    @property
    def stuck(self) -> bool:
        """the run ended because it could no longer progress
        """
    def summary(self) -> dict:
        """the summary so far, as run() returns it (the final one once ended)
        """
    def target(self) -> Any:
        """the current target's cells, numpy int64 array (k, 2) sorted by (y, x); None for unbounded growth
        """


__version__: str


def algorithms() -> list:
    """the registered algorithm names
    """


def check_shape(shape: Any, *, marker: Any = None) -> list[str]:
    """check_shape(shape, *, marker=None) -> list of str

    What `swarmbuild shape check` says of a shape (a file's path, a text grid, (x, y) cells or a (k, 2) array): one line a problem, [] for a buildable one; ValueError when it does not load.
    """


def disassemble(
    *,
    square: int | None = None,
    shape: Any = None,
    marker: Any = None,
    params: dict[str, Any] | None = None,
    algorithm: str = 'communicative',
    robots: int = 10,
    seed: int = 1,
    max_steps: int = 0,
    message_delay: int = 1,
    attach_time: int = 1,
    pickup_time: int = 1,
    entry_radius: float = 0.0,
    entry_margin: int = 4,
    caches: int = 0,
    give_up_steps: float = 50.0,
    stall_steps: int = 12000,
    literal_rules: bool = False,
    lose_robots: str = '',
    freeze_robots: str = '',
    robot_failure_rate: float = 0.0,
    message_loss: float = 0.0,
    message_jitter: int = 0,
    replace: str = '',
    repair_removers: float = 0.5,
    approach_path: str = 'line',
    give_up_rule: str = 'linear',
    inert_fence: str = 'passed',
    block_failure_rate: float = 0.0,
    reenter: str = 'new_point',
    update_order: str = 'sequential_random',
    then_shape: str = '',
) -> dict:
    """A swarm taking a completed structure apart (§7.1), as `swarmbuild disassemble` runs it; returns
    its summary. Give square or shape.

    Keywords (each optional; a keyword given as None is not given)
    --------------------------------------------------------------
    square : int | None = None
        An N x N square target, marker at its centre (fenced square for inert blocks)
    shape : Any = None
        The target: a shape file (text grid, rectangles or PNG; docs/shape-files.md), a text grid, a
        list of (x, y) cells or a (k, 2) array
    marker : Any = None
        The marker's cell (x, y) of a shape given as cells or a grid without one
    params : dict[str, Any] | None = None
        An algorithm's own parameters by full name, like {"hesitant.p": 0.5} (swarmbuild algorithms;
        docs/plugins.md)
    algorithm : str = 'communicative'
        Construction algorithm, by name: communicative (Algorithm 2), inert (Algorithm 1) or another
        registered one (swarmbuild algorithms)
    robots : int = 10
        Number of robots [1..100000, robots]
    seed : int = 1
        Random seed: a run is a pure function of its parameters [0..18446744073709551615]
    max_steps : int = 0
        Stop unfinished after this many steps; 0 picks a generous bound from the target size
        [0..1000000000000, steps]
    message_delay : int = 1
        Steps a block-to-block message takes per hop; 0 delivers at once (§5.1, finite speed)
        [0..100000, steps per hop]
    attach_time : int = 1
        A: steps a robot spends attaching a block (§6) [1..100000, steps]
    pickup_time : int = 1
        Steps a robot spends picking a block up at a cache [0..100000, steps]
    entry_radius : float = 0.0
        Radius of the circle robots enter from (§6.1); 0 puts it entry_margin cells beyond the
        target [0..100000, cells]
    entry_margin : int = 4
        Cells between the target's extent and the entry circle when entry_radius is 0 [0..100000,
        cells]
    caches : int = 0
        K caches placed at random in the workspace (§3); 0: robots enter from the circle holding a
        block (L = 0) [0..10000, caches]
    give_up_steps : float = 50.0
        Gridlock give-up (§4.1): a robot unable to move for k steps leaves with probability min(1,
        k/this) each step; 0 never gives up [0..1000000000000, steps]
    stall_steps : int = 12000
        Report the run stuck after this many steps without an attachment, not counting steps with a
        message in flight (§6.2 used 12000), or 4 x the entry radius if longer [1..1000000000000,
        steps]
    literal_rules : bool = False
        Communicative blocks exactly as the paper states them: whole rows, across cells outside the
        target (fails on many compound shapes; docs/decisions/0002)
    lose_robots : str = ''
        At step T a fraction F of the robots leave for good, with any block they carry (§8;
        docs/faults.md); empty: never [F@T]
    freeze_robots : str = ''
        At step T a fraction F of the robots stop where they are for good, as obstacles (§8); empty:
        never [F@T]
    robot_failure_rate : float = 0.0
        Each working robot fails for good with this probability a step, stopping where it is as an
        obstacle (§8) [0..1, per robot-step]
    message_loss : float = 0.0
        Each block-to-block transmission (message or acknowledgement) is lost with this probability;
        links acknowledge and retransmit (docs/faults.md) [0..0.9]
    message_jitter : int = 0
        Each block-to-block transmission takes up to this many extra steps (uniform), so messages
        can overtake each other; links deliver in order [0..100000, steps]
    replace : str = ''
        Error correction (§7.2; docs/repair.md): at step T the block at lattice cell (X, Y) is found
        faulty and replaced; if none is there yet, the block that lands there later is; repeatable
        (or joined with ';') [X,Y@T]
    repair_removers : float = 0.5
        During a repair, the share of robots setting out for the structure that come empty-handed to
        take the quadrant away (§7.2) [0..1]
    approach_path : str = 'line'
        How a robot moves toward the marker's signal (the paper does not say; docs/reproduce.md):
        line (a digital straight line), axis_first (along x, then y), larger_first (the larger
        coordinate difference first) or random_manhattan (a random axis that reduces the distance,
        each move)
    give_up_rule : str = 'linear'
        How a blocked robot gives up (§4.1; docs/reproduce.md): linear (probability min(1,
        k/give_up_steps) a step), fixed (after give_up_steps steps blocked) or ahead_blocked (as
        linear, counting only steps in which the robot in the way is blocked too)
    inert_fence : str = 'passed'
        Algorithm 1 on a fenced target: a left corner outside the fence counts as passed (passed) or
        is ignored (ignored; docs/reproduce.md)
    block_failure_rate : float = 0.0
        Each attached block but the marker stops answering with this probability a step; its
        neighbours find out and it is replaced by error correction (§7.2, §8; docs/faults.md) [0..1,
        per block-step]
    reenter : str = 'new_point'
        Where a robot that gave up (§4.1) comes back in: new_point (a fresh uniformly random point
        of the entry circle) or same_point (the point of the circle it last entered from;
        docs/reproduce.md)
    update_order : str = 'sequential_random'
        How robots act within a step (docs/decisions/0001): sequential_random (one at a time in a
        fresh random order, each seeing what those before it did) or synchronous (all decide from
        the step's starting state; a random winner takes a contested cell, the others wait; blocks
        appear at the step's end; docs/reproduce.md)
    then_shape : str = ''
        Reuse (docs/reuse.md): from step T the target is the shape in FILE (same marker); the blocks
        it does not keep are taken away and it is built; repeatable (or joined with ';'), taken in
        step order [FILE@T]
    """


def load_plugin(path: str | os.PathLike) -> dict:
    """Loads a plug-in (a shared library built against this swarmbuild, docs/plugins.md) and
    registers its algorithms for run(), World and sweep(); loading the same file again does
    nothing. Returns {"path": absolute path, "sha256": its digest, "algorithms": [names]}, as
    summaries record it. ValueError names the file and what is wrong with it.
    """


def parameters() -> list:
    """the run parameters (world/params.hpp's table): name, default, range, unit, help
    """


def rule(function=None, *, name=None, memory=None, params: dict[str, Any] | None = None, senses=...) -> Any:
    """Declares a robot rule for World(..., controller=f): its name (its algorithm is
    "python:NAME" and its parameters "NAME.KEY"), its robots' memory as numpy fields
    ({"passed_left_corner": bool, "evaluated_at": "i8"}: view.memory is then a numpy record, and
    in a batched rule views.memory a structured array; without it a dict), its parameters
    ({"p": 0.5} or {"p": {"default": 0.5, "range": (0, 1), "help": "..."}}, read as view.params["p"])
    and what its robots sense beside the blocks ("robots", "fence", "answers"; leaving out what a
    rule does not read lets a batched rule keep more of its guesses). Used as @swarmbuild.rule or
    @swarmbuild.rule(name=..., ...); returns the function itself.
    """


def run(
    *,
    square: int | None = None,
    blocks: int | None = None,
    shape: Any = None,
    marker: Any = None,
    params: dict[str, Any] | None = None,
    algorithm: str = 'communicative',
    robots: int = 10,
    seed: int = 1,
    max_steps: int = 0,
    message_delay: int = 1,
    attach_time: int = 1,
    pickup_time: int = 1,
    entry_radius: float = 0.0,
    entry_margin: int = 4,
    caches: int = 0,
    give_up_steps: float = 50.0,
    stall_steps: int = 12000,
    literal_rules: bool = False,
    lose_robots: str = '',
    freeze_robots: str = '',
    robot_failure_rate: float = 0.0,
    message_loss: float = 0.0,
    message_jitter: int = 0,
    replace: str = '',
    repair_removers: float = 0.5,
    approach_path: str = 'line',
    give_up_rule: str = 'linear',
    inert_fence: str = 'passed',
    block_failure_rate: float = 0.0,
    reenter: str = 'new_point',
    update_order: str = 'sequential_random',
    then_shape: str = '',
) -> dict:
    """Runs to the end and returns the summary `swarmbuild run --json` writes (same keys, same values).
    Give exactly one of square, blocks and shape.

    Keywords (each optional; a keyword given as None is not given)
    --------------------------------------------------------------
    square : int | None = None
        An N x N square target, marker at its centre (fenced square for inert blocks)
    blocks : int | None = None
        Unbounded growth until N blocks (marker included) are placed
    shape : Any = None
        The target: a shape file (text grid, rectangles or PNG; docs/shape-files.md), a text grid, a
        list of (x, y) cells or a (k, 2) array
    marker : Any = None
        The marker's cell (x, y) of a shape given as cells or a grid without one
    params : dict[str, Any] | None = None
        An algorithm's own parameters by full name, like {"hesitant.p": 0.5} (swarmbuild algorithms;
        docs/plugins.md)
    algorithm : str = 'communicative'
        Construction algorithm, by name: communicative (Algorithm 2), inert (Algorithm 1) or another
        registered one (swarmbuild algorithms)
    robots : int = 10
        Number of robots [1..100000, robots]
    seed : int = 1
        Random seed: a run is a pure function of its parameters [0..18446744073709551615]
    max_steps : int = 0
        Stop unfinished after this many steps; 0 picks a generous bound from the target size
        [0..1000000000000, steps]
    message_delay : int = 1
        Steps a block-to-block message takes per hop; 0 delivers at once (§5.1, finite speed)
        [0..100000, steps per hop]
    attach_time : int = 1
        A: steps a robot spends attaching a block (§6) [1..100000, steps]
    pickup_time : int = 1
        Steps a robot spends picking a block up at a cache [0..100000, steps]
    entry_radius : float = 0.0
        Radius of the circle robots enter from (§6.1); 0 puts it entry_margin cells beyond the
        target [0..100000, cells]
    entry_margin : int = 4
        Cells between the target's extent and the entry circle when entry_radius is 0 [0..100000,
        cells]
    caches : int = 0
        K caches placed at random in the workspace (§3); 0: robots enter from the circle holding a
        block (L = 0) [0..10000, caches]
    give_up_steps : float = 50.0
        Gridlock give-up (§4.1): a robot unable to move for k steps leaves with probability min(1,
        k/this) each step; 0 never gives up [0..1000000000000, steps]
    stall_steps : int = 12000
        Report the run stuck after this many steps without an attachment, not counting steps with a
        message in flight (§6.2 used 12000), or 4 x the entry radius if longer [1..1000000000000,
        steps]
    literal_rules : bool = False
        Communicative blocks exactly as the paper states them: whole rows, across cells outside the
        target (fails on many compound shapes; docs/decisions/0002)
    lose_robots : str = ''
        At step T a fraction F of the robots leave for good, with any block they carry (§8;
        docs/faults.md); empty: never [F@T]
    freeze_robots : str = ''
        At step T a fraction F of the robots stop where they are for good, as obstacles (§8); empty:
        never [F@T]
    robot_failure_rate : float = 0.0
        Each working robot fails for good with this probability a step, stopping where it is as an
        obstacle (§8) [0..1, per robot-step]
    message_loss : float = 0.0
        Each block-to-block transmission (message or acknowledgement) is lost with this probability;
        links acknowledge and retransmit (docs/faults.md) [0..0.9]
    message_jitter : int = 0
        Each block-to-block transmission takes up to this many extra steps (uniform), so messages
        can overtake each other; links deliver in order [0..100000, steps]
    replace : str = ''
        Error correction (§7.2; docs/repair.md): at step T the block at lattice cell (X, Y) is found
        faulty and replaced; if none is there yet, the block that lands there later is; repeatable
        (or joined with ';') [X,Y@T]
    repair_removers : float = 0.5
        During a repair, the share of robots setting out for the structure that come empty-handed to
        take the quadrant away (§7.2) [0..1]
    approach_path : str = 'line'
        How a robot moves toward the marker's signal (the paper does not say; docs/reproduce.md):
        line (a digital straight line), axis_first (along x, then y), larger_first (the larger
        coordinate difference first) or random_manhattan (a random axis that reduces the distance,
        each move)
    give_up_rule : str = 'linear'
        How a blocked robot gives up (§4.1; docs/reproduce.md): linear (probability min(1,
        k/give_up_steps) a step), fixed (after give_up_steps steps blocked) or ahead_blocked (as
        linear, counting only steps in which the robot in the way is blocked too)
    inert_fence : str = 'passed'
        Algorithm 1 on a fenced target: a left corner outside the fence counts as passed (passed) or
        is ignored (ignored; docs/reproduce.md)
    block_failure_rate : float = 0.0
        Each attached block but the marker stops answering with this probability a step; its
        neighbours find out and it is replaced by error correction (§7.2, §8; docs/faults.md) [0..1,
        per block-step]
    reenter : str = 'new_point'
        Where a robot that gave up (§4.1) comes back in: new_point (a fresh uniformly random point
        of the entry circle) or same_point (the point of the circle it last entered from;
        docs/reproduce.md)
    update_order : str = 'sequential_random'
        How robots act within a step (docs/decisions/0001): sequential_random (one at a time in a
        fresh random order, each seeing what those before it did) or synchronous (all decide from
        the step's starting state; a random winner takes a contested cell, the others wait; blocks
        appear at the step's end; docs/reproduce.md)
    then_shape : str = ''
        Reuse (docs/reuse.md): from step T the target is the shape in FILE (same marker); the blocks
        it does not keep are taken away and it is built; repeatable (or joined with ';'), taken in
        step order [FILE@T]
    """


def sweep(
    config: dict | str | os.PathLike,
    threads: int | None = None,
    out: str | os.PathLike | None = None,
    *,
    resume: bool = False,
    force: bool = False,
    rule=None,
    batched: bool = False,
    base: str | None = None,
    processes: int | None = None,
    as_frame: bool = False,
) -> Any:
    """Runs a sweep config through the sweep engine, as `swarmbuild sweep` does, and returns
    results.csv's rows as a list of dicts (typed values), or with as_frame=True as a pandas DataFrame.

    Parameters
    ----------
    config : dict | str | os.PathLike
        A TOML file's path, or a dict of the same shape: runs, seed, series, series_every, pair,
        plugins, target, params (an algorithm's own as {"hesitant": {"p": 0.5}} or
        {"hesitant.p": 0.5}), grid ({"hesitant.p": [0.1, 1.0]} sweeps one). Numbers may be numpy
        scalars, lists numpy arrays.
    threads : int | None = None
        Worker threads; None or 0 uses every core.
    out : str | os.PathLike | None = None
        A folder to keep results.csv, sweep.json (and with series = true the series files) in;
        None: a temporary one. A folder holding another sweep's results is refused (ValueError,
        as the CLI refuses it) unless resume or force is given.
    resume : bool = False
        Keep the runs already recorded in out and run only the missing ones (the same config:
        its sweep.json must agree), as `swarmbuild sweep --resume`.
    force : bool = False
        Replace the results out holds, as `swarmbuild sweep --force`.
    rule : a function, or None
        A robot rule in Python (as World's controller) for the points whose algorithm is
        "python:NAME" (on the blocks of algorithm `base`, the baseline's by default), or, when no
        point names it, for every point, on the blocks of the points' algorithm.
    batched : bool = False
        The rule is in its batched form (World(..., batched=True)).
    base : str | None = None
        The algorithm whose blocks the rule's points run with.
    processes : int | None = None
        Run the runs in that many worker processes forked from this one (the rows are the same
        whatever the number); a rule's runs otherwise go one at a time in this process.
    as_frame : bool = False
        Return a pandas DataFrame (Debian's python3-pandas).

    Ctrl-C stops the sweep's threads (or worker processes) and raises KeyboardInterrupt; out is
    left as a killed `swarmbuild sweep` leaves it (the finished runs' rows, for resume=True; no
    temporary file).
    """
