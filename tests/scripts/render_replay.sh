#!/usr/bin/env bash
# The replay page in a real browser: `mapfbench render` of a solved PIBT run is loaded in headless
# Chromium at #t=5, and the screenshot must show every agent's colour at its cell of timestep 5
# (and the floor where no agent or goal is); an invalid solution must show its violation, in the
# page's text and as a red ring at the conflict. The PNG writer's image is checked the same way.
# Exit 77 (skipped) only where no Chromium is installed; .ci/run installs it through
# scripts/setup-deps.sh --with-browser.  $1 = mapfbench binary.
set -euo pipefail
bin="$1"
py="${MAPFBENCH_PYTHON:-python3}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "render_replay.sh: $*" >&2; exit 1; }

browser=""
for b in chromium chromium-browser google-chrome; do
  if command -v "$b" >/dev/null; then browser="$b"; break; fi
done

map=data/maps/random-32-32-10-seed1.map
scen=data/scen/random-32-32-10-seed1-random-1.scen
"$bin" solve --map "$map" --scen "$scen" --agents 30 --planner pibt --no-warmup \
  --output "$tmp/pibt.txt" >/dev/null
"$bin" render --map "$map" --scen "$scen" --solution "$tmp/pibt.txt" --output "$tmp/pibt.html" \
  --png "$tmp/pibt-t5.png" --time 5 --cell 20 >"$tmp/out"
grep -q '^valid: agents=30 ' "$tmp/out" || fail "render of a valid solution: $(cat "$tmp/out")"
grep -q 'https\?://' "$tmp/pibt.html" && fail "the page refers to the network: $(grep -o 'https\?://[^"]*' "$tmp/pibt.html" | head -1)"

# Two agents on a 8x8 map that meet at (1,0) at t=1: a bare (headerless) solution, no scenario.
printf '0:(0,0),(2,0),\n1:(1,0),(1,0),\n2:(1,0),(1,1),\n' >"$tmp/bad.txt"
set +e
"$bin" render --map tests/data/empty-8-8.map --solution "$tmp/bad.txt" --output "$tmp/bad.html" \
  --png "$tmp/bad.png" --cell 20 >"$tmp/out"
rc=$?
set -e
[[ $rc -eq 1 ]] || fail "render of an invalid solution: exit $rc, expected 1"
grep -q '^invalid: vertex_conflict at t=1, agents 0 and 1: ' "$tmp/out" || fail "verdict: $(cat "$tmp/out")"

# check.py HTML PNG T: every agent's centre pixel has its colour at timestep T; a free cell that
# holds no agent and no goal at T is floor-coloured. [--ring X Y]: the violation's red ring
# around cell (X, Y).
cat >"$tmp/check.py" <<'EOF'
import json, re, struct, sys, zlib

def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width = 8, b"", None
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        crc = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])[0]
        assert zlib.crc32(kind + body) & 0xFFFFFFFF == crc, f"bad CRC in {kind}"
        if kind == b"IHDR":
            width, height, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and ctype in (2, 6) and interlace == 0, (depth, ctype, interlace)
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride, rows, prev = zlib.decompress(idat), width * bpp, [], bytearray(width * bpp)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return lambda x, y: tuple(rows[y][x * bpp:x * bpp + 3])

html, png, t = sys.argv[1], sys.argv[2], int(sys.argv[3])
page = open(html, encoding="utf-8").read()
d = json.loads(re.search(r'id="mapfbench-data">(.*?)</script>', page, re.S).group(1))
px, cell = read_png(png), 20
W = d["width"]
hexrgb = lambda h: tuple(int(h[i:i + 2], 16) for i in (1, 3, 5))
at = d["configs"][t]
for i, c in enumerate(at):
    if c in at[i + 1:]:
        continue  # two agents in one cell (a vertex conflict): the later one is drawn on top
    x, y = c % W, c // W
    got = px(x * cell + cell // 2, y * cell + cell // 2)
    assert got == hexrgb(d["colours"][i]), f"agent {i} at ({x},{y}) t={t}: pixel {got}, colour {d['colours'][i]}"
goals = {g[2] for g in d["goals"]}
free = [c for c in range(W * d["height"]) if d["cells"][c] == "." and c not in at and c not in goals]
for c in free[:50]:
    got = px((c % W) * cell + cell // 2, (c // W) * cell + cell // 2)
    assert got == (246, 246, 246), f"free cell ({c % W},{c // W}): pixel {got}"
if len(sys.argv) > 4 and sys.argv[4] == "--ring":
    x, y = int(sys.argv[5]), int(sys.argv[6])
    r, g, b = px(x * cell + cell // 2 + 9, y * cell + cell // 2)
    assert r > 200 and g < 80 and b < 80, f"no red ring right of ({x},{y}): {(r, g, b)}"
moved = sum(a != b for a, b in zip(d["configs"][0], at))
print(f"ok: {len(at)} agents at t={t} ({moved} moved since t=0), {min(50, len(free))} free cells")
EOF

# The PNG writer first: it needs no browser.
"$py" "$tmp/check.py" "$tmp/pibt.html" "$tmp/pibt-t5.png" 5 >/dev/null || fail "render --png at t=5"
"$py" "$tmp/check.py" "$tmp/bad.html" "$tmp/bad.png" 1 --ring 1 0 >/dev/null || fail "render --png of the violation"

if [[ -z "$browser" ]]; then
  echo "render_replay.sh: skipped the browser half: no chromium (scripts/setup-deps.sh --with-browser installs it)"
  exit 77
fi
# Without these flags Chromium waits for the network, a keyring or an update server.
shot() {
  local url="$1" out="$2"
  rm -rf "$tmp/profile"
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$tmp/profile" --force-device-scale-factor=1 --hide-scrollbars \
    --window-size=900,900 --virtual-time-budget=3000 "${@:3}" "$url" >"$out" 2>"$tmp/browser.log" ||
    { cat "$tmp/browser.log" >&2; fail "chromium failed on $url"; }
}
shot "file://$tmp/pibt.html#t=5&cell=20" "$tmp/log" --screenshot="$tmp/shot.png"
"$py" "$tmp/check.py" "$tmp/pibt.html" "$tmp/shot.png" 5 || fail "the page at #t=5"
shot "file://$tmp/bad.html#t=1&cell=20" "$tmp/log" --screenshot="$tmp/bad-shot.png"
"$py" "$tmp/check.py" "$tmp/bad.html" "$tmp/bad-shot.png" 1 --ring 1 0 || fail "the violation at #t=1"
shot "file://$tmp/bad.html#t=1&cell=20" "$tmp/dom.html" --dump-dom
grep -q 'data-ready="1"' "$tmp/dom.html" || fail "the page's script did not finish"
grep -q 'invalid: vertex_conflict at t=1, agents 0 and 1: agents 0 and 1 both at (1,0) at t=1' \
  "$tmp/dom.html" || fail "the violation is not in the page's text"
grep -q 't = 1 / 2' "$tmp/dom.html" || fail "the clock does not say t = 1 / 2"
echo "render_replay: ok"
