"""The Python face of the C++ harness: solve one instance, run a lifelong instance, validate a
solution, list what is registered, run a sweep. Every run goes through the harness the CLI
uses, so a record from solve() is the record `mapfbench solve` prints for the same run (and
lifelong()'s the one `mapfbench lifelong` prints)."""

import json
import os

from mapfbench import _core
from mapfbench._core import Error, Instance, Map, Scenario


class InvalidSolution(Error):
    """A solution the independent validator rejects; `violation` says where (kind, timestep,
    agent, other, message)."""

    def __init__(self, violation):
        super().__init__("invalid solution (%s) at t=%d: %s"
                         % (violation.kind, violation.timestep, violation.message))
        self.violation = violation
        self.kind = violation.kind
        self.timestep = violation.timestep
        self.agent = violation.agent
        self.other = violation.other


class SolveResult:
    """What solve() returns. Unpacks as `record, solution`; `instance` is the Instance solved.

    record   -- the result record (dict), the same keys and values as `mapfbench solve` prints
    solution -- int32 array (T + 1, N, 2) of (x, y) per timestep and agent, or None when the run
                did not produce a valid solution (see record["status"] and record["error"])
    """

    __slots__ = ("record", "solution", "instance")

    def __init__(self, record, solution, instance):
        self.record = record
        self.solution = solution
        self.instance = instance

    def __iter__(self):
        yield self.record
        yield self.solution

    def __repr__(self):
        r = self.record
        return ("<SolveResult %s on %s N=%s: %s, soc=%s, tnbe_ms=%s>"
                % (r.get("label"), r.get("map_name"), r.get("agents"), r.get("status"),
                   r.get("soc"), r.get("tnbe_ms")))


def solve(map, scen=None, agents=None, planner=None, params=None, *, seed=0, threads=1,
          time_limit=60.0, step_time_limit=None, label=None, warmup=True):
    """Runs `planner` on the first `agents` agents of `scen` on `map`, as `mapfbench solve` does:
    the harness times it, validates the solution independently and builds the result record.

    map, scen -- paths (or a Map and a Scenario); or pass an Instance as `map` and leave scen and
                 agents out
    params    -- planner parameters, {"horizon": 10, "grouper": "conflict_components"}; nested
                 dicts are components with their own parameters, {"congestion": {"name":
                 "enlarge", "max_rounds": 5}}
    seed, threads, time_limit (seconds), step_time_limit (ms, online planners), label -- as
                 the CLI's --seed, --threads, --time-limit, --step-time-limit, --label
    warmup    -- solve once untimed first, as the CLI does (False: --no-warmup, a cold start)

    Returns a SolveResult (unpacks as `record, solution`). Bad input (files, planner names,
    parameters) raises mapfbench.Error with the CLI's message; a planner that fails, times out
    or returns an invalid solution is reported in the record, as in a sweep.
    """
    if planner is None:
        raise TypeError("solve() needs the planner, e.g. planner='fhhf'")
    instance = None
    if isinstance(map, Instance):
        if scen is not None or agents is not None:
            raise TypeError("solve(instance, ...) takes no scen or agents: the instance has them")
        instance = map
    else:
        if scen is None or agents is None:
            raise TypeError("solve() needs map, scen and agents (or an Instance)")
        if isinstance(map, Map) or isinstance(scen, Scenario):
            instance = Instance(map, scen, int(agents))
    return SolveResult(*_core._solve(
        None if instance else map, None if instance else scen,
        instance.num_agents if instance else int(agents), str(planner), params, int(seed),
        int(threads), float(time_limit),
        None if step_time_limit is None else float(step_time_limit),
        "" if label is None else str(label), instance, bool(warmup)))


class LifelongResult:
    """What lifelong() returns. Unpacks as `record, solution, events`.

    record   -- the lifelong record (dict), the same keys and values as `mapfbench lifelong`
                prints (docs/lifelong.md)
    solution -- int32 array (T + 1, N, 2) of (x, y) per step and agent, or None (solution=False,
                or a run that stopped before its first step)
    events   -- int32 array (E, 6), one row per finished errand: t, agent, task, errand, x, y
                (the CLI's --events), or None with the solution
    """

    __slots__ = ("record", "solution", "events")

    def __init__(self, record, solution, events):
        self.record = record
        self.solution = solution
        self.events = events

    def __iter__(self):
        yield self.record
        yield self.solution
        yield self.events

    def __repr__(self):
        r = self.record
        return ("<LifelongResult %s on %s N=%s: %s, throughput=%s over %s steps>"
                % (r.get("label"), r.get("map_name"), r.get("agents"), r.get("status"),
                   r.get("throughput"), r.get("steps")))


_lifelong_serial = [0]


def lifelong(problem=None, planner=None, params=None, *, steps, map=None, agents=None,
             tasks_seed=0, errands=1, tasks=0, reveal=1.5, scheduler="greedy",
             scheduler_params=None, seed=0, threads=1, time_limit=3600.0, step_time_limit=None,
             label=None, solution=True):
    """Runs an online planner on a lifelong MAPF instance for `steps` steps, as
    `mapfbench lifelong` does: the same loop, checks and record.

    problem   -- a League of Robot Runners problem (.json); `agents` then runs its first N
                 agents instead of its teamSize. Or leave it out and give `map` (a MovingAI
                 .map) with `agents`, `tasks_seed`, `errands` per task, `tasks` in the list (0:
                 10 x agents) and `reveal` (open tasks as a multiple of the agents): the CLI's
                 --map, --agents, --tasks-seed, --errands, --tasks, --reveal
    planner   -- a registered planner's name ("fhhf", "pibt", "windowed", ...), or a
                 mapfbench.OnlinePlanner subclass that defines set_goals(goals) (registered for
                 this run only)
    params, scheduler, scheduler_params, seed, threads, time_limit (seconds), step_time_limit
                 (ms), label -- as the CLI's --set, --scheduler, --scheduler-set, --seed,
                 --threads, --time-limit, --step-time-limit, --label
    solution  -- keep the executed solution and the finished errands (False saves the memory)

    Returns a LifelongResult (unpacks as `record, solution, events`). Bad input raises
    mapfbench.Error with the CLI's message; what happens once the run started (an invalid step,
    a scheduler error, the time limit) is in the record.
    """
    if planner is None:
        raise TypeError("lifelong() needs the planner, e.g. planner='fhhf'")
    if (problem is None) == (map is None):
        raise TypeError("lifelong() needs a problem file, or map= with agents=")
    if map is not None and agents is None:
        raise TypeError("lifelong(map=...) needs agents=, the team size")
    registration = None
    if isinstance(planner, type):
        from mapfbench._components import register
        _lifelong_serial[0] += 1
        name = "py_lifelong_%s_%d" % (planner.__name__, _lifelong_serial[0])
        registration = register("planner", name, planner)
        planner_name = name
        if label is None:
            label = planner.__name__
    else:
        planner_name = str(planner)
    try:
        out = _core._lifelong(
            problem, map, 0 if agents is None else int(agents), int(tasks_seed), int(errands),
            int(tasks), float(reveal), planner_name, params, str(scheduler), scheduler_params,
            int(steps), int(seed), int(threads), float(time_limit),
            None if step_time_limit is None else float(step_time_limit),
            "" if label is None else str(label), bool(solution))
    finally:
        if registration is not None:
            registration.remove()
    return LifelongResult(*out)


def find_violation(instance, solution):
    """The first violation of `solution` (array (T, N, 2) of (x, y), or (T, N) of cell ids) on
    `instance`, in time order, or None when it is valid."""
    return _core._find_violation(instance, solution)


def validate(instance, solution):
    """Checks `solution` against `instance` alone (the planner that made it is not trusted).
    Returns its metrics {soc, soc_lb, makespan, makespan_lb, sub_optimality}; raises
    InvalidSolution (a mapfbench.Error) naming the first violation."""
    violation = _core._find_violation(instance, solution)
    if violation is not None:
        raise InvalidSolution(violation)
    return _core._metrics(instance, solution)


def catalog():
    """Every registered planner and component, as `mapfbench list --json` prints it:
    [{role, components: [{name, doc, params: [{key, type, default, doc, ...}]}]}]."""
    return _core._catalog()


def planners():
    """The registered planners: [{name, doc, params: [...]}]."""
    for role in _core._catalog():
        if role["role"] == "planner":
            return role["components"]
    return []


def components(role=None):
    """The registered FHHF stage components, {role: [{name, doc, params}]}; with `role`, that
    role's list (e.g. components("grouper"))."""
    roles = {r["role"]: r["components"] for r in _core._catalog() if r["role"] != "planner"}
    if role is None:
        return roles
    if role not in roles:
        raise Error("unknown role '%s'; available: %s" % (role, ", ".join(sorted(roles))))
    return roles[role]


class Sweep:
    """A sweep configuration (docs/sweeps.md) run by the C++ sweep runner, as `mapfbench sweep`.

        sweep = mapfbench.Sweep("configs/demo.yaml")
        summary = sweep.run(out="results/demo", progress=lambda rec, done, total: ...)

    `config` is a path to a YAML file or a dict with the same keys (relative paths then resolve
    against `base_dir`, default the working directory). Components registered from Python can
    be named in it like any other (isolation: none only).
    """

    def __init__(self, config, *, base_dir=None):
        if isinstance(config, dict):
            # JSON is YAML, so the dict goes through the same strict parser as a file.
            text = json.dumps(config, indent=1)
            self._sweep = _core._Sweep.parse(text, "<sweep dict>",
                                             os.fspath(base_dir or os.getcwd()))
        else:
            self._sweep = _core._Sweep.load(config)

    @classmethod
    def from_yaml(cls, text, *, base_dir=None, source="<sweep yaml>"):
        """A sweep from YAML text (messages name `source` and the line)."""
        self = cls.__new__(cls)
        self._sweep = _core._Sweep.parse(text, source, os.fspath(base_dir or os.getcwd()))
        return self

    @property
    def name(self):
        return self._sweep.name

    @property
    def default_out(self):
        """Where run() writes without `out`: results/<name>, as the CLI."""
        return self._sweep.default_out

    def plan(self, out=None):
        """The runs the sweep expands to, in order (what `--dry-run` lists): one dict per run
        with run_id, unit, label, planner, map_name, map, scen, agents, seed, horizon,
        threads, time_limit_s, matched_run_id."""
        return self._sweep.plan(None if out is None else os.fspath(out))

    def run(self, out=None, *, jobs=1, resume=False, shard=None, progress=None):
        """Runs the sweep into `out` (results.jsonl, config.resolved.yaml, plan.jsonl).

        progress -- None: the CLI's progress on stderr; False: none; a callable
                    progress(record, done, total), called after each run's record is stored
                    (one call at a time; an exception it raises, or Ctrl-C, stops the sweep
                    after that record, which stays recorded)
        shard    -- (index, count) to run one shard, as --shard I/N
        Returns {out, results, planned, skipped, ran, failed, seconds}.
        """
        index, count = (0, 1) if shard is None else shard
        callback = progress if callable(progress) else None
        show = progress is None or progress is True
        return self._sweep.run(None if out is None else os.fspath(out), int(jobs), bool(resume),
                               int(index), int(count), callback, show)

    def results(self, out=None):
        """The results in `out` (default: default_out) as a DataFrame (analysis.load_results)."""
        from mapfbench.analysis import load_results
        return load_results(self.default_out if out is None else out)

    def __repr__(self):
        return "<mapfbench.Sweep %r>" % (self.name or self._sweep.source)
