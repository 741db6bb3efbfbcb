"""Components written in Python: an FHHF grouper, resolver or congestion module, or a whole
online planner, registered at run time under a name and then chosen by that name like any C++
component: in solve() params, in a Sweep, and in the record's `components`.

    class ConflictComponents(mapfbench.Grouper):
        '''agents linked by detected conflicts share a group'''
        def group(self, ctx, agents, conflicts):
            ...                       # one label per agent, or a list of groups
    mapfbench.register("grouper", "py_conflict_components", ConflictComponents)
    mapfbench.solve(..., planner="fhhf", params={"grouper": "py_conflict_components"})

A component class is built once per run as Class(params, ctx) (or Class(params), or Class()):
`params.get(key, default, doc)` reads a parameter as a C++ component does (its type is the
default's; `at_least=`, `greater_than=`, `at_most=`, `less_than=` declare a range; the value is
recorded in the run's params and unknown keys are rejected), and `ctx`
holds the run's `seed` and `threads`. Cells are ids y * width + x (ctx.map.cell(x, y),
ctx.map.xy(cell)). Every solution is validated like any planner's.

Threads: FHHF resolves groups in parallel; a Python component's calls are serialized (one at a
time, under the GIL), so a component needs no locking. For the same solution at any thread
count, as FHHF promises, a stage's result must depend only on its arguments, not on the order
of earlier calls. Registrations live in this process only (the CLI and other processes never
see them) and are removed at exit.
"""

import collections
import inspect

Context = collections.namedtuple("Context", "seed threads")
Context.__doc__ = "The run's settings a component may need besides its parameters."

ROLES = ("planner", "grouper", "resolver", "congestion")


class Grouper:
    """FHHF stage 3: split the still-conflicting agents into groups replanned separately.

    group(ctx, agents, conflicts) gets the agents (int32 array, ascending ids) and the detected
    conflicting pairs among them ((k, 2) int32 array) and returns either one label per agent
    (agents with equal labels share a group) or a list of groups (each a list of agent ids).
    Every agent must be in exactly one group; the order does not matter.
    """

    def __init__(self, params=None, ctx=None):
        pass

    def group(self, ctx, agents, conflicts):
        raise NotImplementedError


class Resolver:
    """FHHF stage 4: plan one group for H steps around the committed agents; may fail.

    resolve(ctx, group, committed) gets the group's agent ids and the committed agents'
    reservations (committed.move_allowed(from_cell, to_cell, k), committed.occupant(cell, k)) and
    returns None when it cannot, else an array (len(group), H + 1) of cell ids (or
    (len(group), H + 1, 2) of (x, y)): row i is group[i]'s path, starting at its current cell,
    unit moves, no conflict with the committed agents or within the group (checked).
    """

    def __init__(self, params=None, ctx=None):
        pass

    def resolve(self, ctx, group, committed):
        raise NotImplementedError


class CongestionModule:
    """FHHF stage 5: enlarge a group whose replanning failed.

    enlarge(ctx, round, group, committed, paths) gets the retry number, the group (ascending
    ids), a bool mask of the committed agents and every agent's current H-step path ((N, H + 1)
    cell ids), and returns the enlarged group (ascending; the old members plus committed agents
    to release), or None to give up (FHHF then takes its always-valid one-step fallback).
    """

    def __init__(self, params=None, ctx=None):
        pass

    def enlarge(self, ctx, round, group, committed, paths):
        raise NotImplementedError


class OnlinePlanner:
    """A whole online planner, stepped by the framework's loop (TNBE and per-step times are
    measured as for every online planner, and every step is checked as it is produced).

    reset(instance) prepares for an Instance; step() returns the next configuration: (N,) cell
    ids or (N, 2) of (x, y) (step(remaining_ms) also works). The run ends when every agent is
    at its goal, at the step limit (the `max_steps` parameter, default the class attribute
    max_steps), or at the deadline. stats() may return a dict for the record's stats.

    A planner that also defines set_goals(goals) runs lifelong MAPF (a sweep's `lifelong:`
    section): before every step it gets every agent's goal as (N,) cell ids, changed or not.
    """

    max_steps = 10000

    def __init__(self, params=None, ctx=None):
        pass

    def reset(self, instance):
        raise NotImplementedError

    def step(self):
        raise NotImplementedError

    def stats(self):
        return {}


# ---------------------------------------------------------------------------------------------
# What the C++ adapters call: the user's object behind a fixed, checked interface.


def _group_members(result, agents):
    """A grouper's result -> (members, offsets): groups as one flat array and their bounds."""
    import numpy as np
    if result is None:
        raise ValueError("group() returned None; return one label per agent or a list of groups")
    if isinstance(result, np.ndarray) and result.ndim == 1 and result.dtype.kind in "iu":
        labels = result
    else:
        items = list(result)
        if all(isinstance(x, (int, np.integer)) and not isinstance(x, bool) for x in items):
            labels = np.asarray(items, dtype=np.int64)
        else:
            groups = [np.asarray(list(g), dtype=np.int64).ravel() for g in items]
            sizes = np.array([len(g) for g in groups], dtype=np.int64)
            members = (np.concatenate(groups) if groups else np.zeros(0, dtype=np.int64))
            offsets = np.concatenate([[0], np.cumsum(sizes)])
            return members.astype(np.int32), offsets.astype(np.int32)
    if len(labels) != len(agents):
        raise ValueError("group() returned %d labels for %d agents" % (len(labels), len(agents)))
    _, inverse, counts = np.unique(labels, return_inverse=True, return_counts=True)
    order = np.lexsort((np.asarray(agents), inverse))
    members = np.asarray(agents)[order]
    offsets = np.concatenate([[0], np.cumsum(counts)])
    return members.astype(np.int32), offsets.astype(np.int32)


def _as_cells(ctx, result, rows, method):
    import numpy as np
    arr = np.asarray(result)
    if arr.ndim == 3 and arr.shape[-1] == 2:  # (x, y) coordinates
        arr = ctx.map.cells(arr.reshape(-1, 2)).reshape(arr.shape[:2])
    if arr.dtype.kind not in "iu":
        raise ValueError("%s() must return integer cell ids or (x, y), got dtype %s"
                         % (method, arr.dtype))
    return np.ascontiguousarray(arr, dtype=np.int32)


class _Grouper:
    __slots__ = ("obj",)

    def __init__(self, obj):
        self.obj = obj

    def _mapfbench_group(self, ctx, agents, conflicts):
        return _group_members(self.obj.group(ctx, agents, conflicts), agents)


class _Resolver:
    __slots__ = ("obj",)

    def __init__(self, obj):
        self.obj = obj

    def _mapfbench_resolve(self, ctx, group, committed):
        result = self.obj.resolve(ctx, group, committed)
        if result is None or result is False:
            return None
        return _as_cells(ctx, result, len(group), "resolve")


class _Congestion:
    __slots__ = ("obj",)

    def __init__(self, obj):
        self.obj = obj

    def _mapfbench_enlarge(self, ctx, round, group, committed, paths):
        import numpy as np
        result = self.obj.enlarge(ctx, round, group, committed, paths)
        if result is None or result is False:
            return None
        return np.ascontiguousarray(np.asarray(result).ravel(), dtype=np.int32)


class _Planner:
    __slots__ = ("obj", "_mapfbench_max_steps", "_mapfbench_goal_changes", "_takes_budget")

    def __init__(self, obj, max_steps):
        self.obj = obj
        self._mapfbench_max_steps = max_steps
        # Defining set_goals is the declaration that the planner takes goal changes.
        self._mapfbench_goal_changes = callable(getattr(obj, "set_goals", None))
        self._takes_budget = _accepts(obj.step, 1)

    def _mapfbench_reset(self, instance):
        self.obj.reset(instance)

    def _mapfbench_step(self, remaining_ms):
        return self.obj.step(remaining_ms) if self._takes_budget else self.obj.step()

    def _mapfbench_set_goals(self, goals):
        self.obj.set_goals(goals)

    def _mapfbench_stats(self):
        stats = getattr(self.obj, "stats", None)
        return stats() if callable(stats) else {}


_ADAPTERS = {"grouper": _Grouper, "resolver": _Resolver, "congestion": _Congestion}
_METHODS = {"planner": ("reset", "step"), "grouper": ("group",), "resolver": ("resolve",),
            "congestion": ("enlarge",)}


def _accepts(fn, n):
    """Can `fn` be called with n positional arguments?"""
    try:
        inspect.signature(fn).bind(*range(n))
        return True
    except TypeError:
        return False
    except ValueError:  # no signature (a builtin): assume the documented form
        return True


def _construct(cls, params, ctx):
    for args in ((params, ctx), (params,), ()):
        if _accepts(cls, len(args)):
            return cls(*args)
    return cls(params, ctx)  # raises the TypeError that says what is wrong


def _factory(role, cls):
    def make(params, ctx):
        ctx = Context(*ctx)
        if role == "planner":
            max_steps = params.get("max_steps", int(getattr(cls, "max_steps", 10000)),
                                   "step limit before giving up", at_least=1)
            return _Planner(_construct(cls, params, ctx), max_steps)
        return _ADAPTERS[role](_construct(cls, params, ctx))
    return make


# ---------------------------------------------------------------------------------------------
# Registration


class Registration:
    """A registered Python component; remove() unregisters it. As a context manager it is
    unregistered when the block ends."""

    def __init__(self, role, name):
        self.role = role
        self.name = name

    def remove(self):
        """Unregisters the component; False when it was already gone."""
        from mapfbench import _core
        return _core._unregister(self.role, self.name)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.remove()
        return False

    def __repr__(self):
        return "<mapfbench.Registration %s '%s'>" % (self.role, self.name)


def register(role, name, cls=None, *, doc=None, replace=False):
    """Registers the Python component class `cls` as `name` for `role` ("grouper",
    "resolver", "congestion" or "planner") and returns a Registration. Without `cls` it is a
    decorator:

        @mapfbench.register("grouper", "py_single")
        class Single(mapfbench.Grouper):
            def group(self, ctx, agents, conflicts):
                return [agents]

    doc     -- the one-line description `mapfbench.components()` shows (default: the first
               line of the class docstring)
    replace -- replace an earlier Python registration of the same name (re-running a notebook
               cell); a built-in C++ component is never replaced
    """
    if cls is None:
        def decorate(c):
            register(role, name, c, doc=doc, replace=replace)
            return c
        return decorate
    from mapfbench import _core
    if role not in ROLES:
        raise _core.Error("unknown role '%s' for a Python component; available: %s"
                          % (role, ", ".join(sorted(ROLES))))
    missing = [m for m in _METHODS[role] if not callable(getattr(cls, m, None))]
    if missing:
        raise _core.Error("%s '%s': %r has no %s() method" % (role, name, cls, missing[0]))
    if doc is None:
        lines = (inspect.getdoc(cls) or "").strip().splitlines()
        doc = lines[0] if lines and inspect.getdoc(cls) != inspect.getdoc(_BASES[role]) else (
            "Python %s %s" % (role, getattr(cls, "__qualname__", name)))
    if replace and (role, name) in _core._registered_from_python():
        _core._unregister(role, name)
    _core._register(role, name, doc, _factory(role, cls))
    return Registration(role, name)


def unregister(role, name):
    """Unregisters a component registered from Python; False when there was none."""
    from mapfbench import _core
    return _core._unregister(role, name)


def registered():
    """[(role, name)] of every component registered from Python in this process."""
    from mapfbench import _core
    return list(_core._registered_from_python())


_BASES = {"planner": OnlinePlanner, "grouper": Grouper, "resolver": Resolver,
          "congestion": CongestionModule}
