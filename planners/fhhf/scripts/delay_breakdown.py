#!/usr/bin/env python3
"""Where a solution's delay comes from (docs/quality.md, "What holds FHHF's quality back"): per
agent, the delay is its cost (the time of its last arrival on its goal) minus its single-agent
distance; it splits into the delay before the first arrival and the time lost by departures (an
agent that rests on its goal, steps off and comes back pays all the time it rested).

Usage: planners/fhhf/scripts/delay_breakdown.py MAP SOLUTION   (SOLUTION in LaCAM format, as
written by `mapfbench solve --output`)
"""

import collections
import re
import sys

CELL = re.compile(r"\((\d+),(\d+)\)")


def read_map(path):
    with open(path) as f:
        lines = f.read().split("\n")
    height = int(lines[1].split()[1])
    width = int(lines[2].split()[1])
    rows = lines[4 : 4 + height]
    if len(rows) != height or any(len(r) < width for r in rows):
        sys.exit(f"error: {path}: the map has fewer rows or columns than its header says")
    return width, height, rows


def distance(width, height, rows, start, goal):
    """Breadth-first distance on the 4-connected grid ('.', 'G', 'S' passable)."""
    seen = {goal: 0}
    queue = collections.deque([goal])
    while queue:
        x, y = queue.popleft()
        if (x, y) == start:
            return seen[(x, y)]
        for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if (
                0 <= nx < width
                and 0 <= ny < height
                and rows[ny][nx] in ".GS"
                and (nx, ny) not in seen
            ):
                seen[(nx, ny)] = seen[(x, y)] + 1
                queue.append((nx, ny))
    sys.exit(f"error: no path from {start} to {goal}")


def read_solution(path):
    goals, steps = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("goals="):
                goals = [tuple(map(int, c)) for c in CELL.findall(line)]
            m = re.match(r"^(\d+):(.*)", line)
            if m:
                steps.append([tuple(map(int, c)) for c in CELL.findall(m.group(2))])
    if goals is None or not steps:
        sys.exit(f"error: {path}: no goals= line or no solution rows (LaCAM format expected)")
    return goals, steps


def breakdown(width, height, rows, goals, steps):
    total = before = lost = departures = departing = 0
    for a, goal in enumerate(goals):
        path = [s[a] for s in steps]
        last = len(path) - 1
        while last > 0 and path[last - 1] == goal:
            last -= 1
        if path[last] != goal:
            sys.exit(f"error: agent {a} does not end on its goal")
        first = next(t for t, c in enumerate(path) if c == goal)
        d = distance(width, height, rows, path[0], goal)
        k = sum(1 for t in range(1, len(path)) if path[t - 1] == goal and path[t] != goal)
        total += last - d
        before += first - d
        lost += last - first
        departures += k
        departing += k > 0
    return {
        "agents": len(goals),
        "delay": total,
        "before_first_arrival": before,
        "lost_to_departures": lost,
        "departures": departures,
        "departing_agents": departing,
    }


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__.strip().split("\n\n")[-1])
    width, height, rows = read_map(argv[1])
    goals, steps = read_solution(argv[2])
    print(" ".join(f"{k} {v}" for k, v in breakdown(width, height, rows, goals, steps).items()))


if __name__ == "__main__":
    main(sys.argv)
