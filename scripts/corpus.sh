#!/usr/bin/env bash
# Runs a folder of engine files written elsewhere (.fis, .fcl, .fll) through the `fuzzy` command and
# the installed peers, and prints one row per file and one summary line per format
# (docs/corpus.md). For each file: `fuzzy check` (does it load, which dialect, how many reading
# notes), `fuzzy eval` on 64 seeded points inside the input ranges, `fuzzy convert` to every other
# format and back (each converted file and each file converted back evaluated on the same points
# and compared bit for bit with the original, or the refusal recorded), and the peers: Octave's
# readfis/evalfis for .fis (against `--compat octave`) and the fuzzylite 6.0 binary, which imports
# .fll, .fis and .fcl (against `--compat fuzzylite`), agreeing within 1e-9 x max(1, |y|) where the
# peer loads the file. Not part of ctest: the files are not in the repository.
#
# Usage: bash scripts/corpus.sh DIR [BUILD_DIR]
#   CORPUS_DETAILS=FILE  where the messages (errors, refusals, differences) go, one line each
#                        (default: ${TMPDIR:-/tmp}/corpus-details.txt)
#   CORPUS_JOBS=N        files run at once (default 2)
#   CORPUS_POINTS=N      points per file (default 64)
#   CORPUS_OCTAVE_SECONDS=S  a file whose first 8 points take Octave more than 8/N of S seconds
#                        is compared with Octave on those 8 only (default 10)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="${1:?usage: corpus.sh DIR [BUILD_DIR]}"
build="${2:-$root/build}"
fuzzy="$build/apps/fuzzy"
[ -x "$fuzzy" ] || { echo "corpus: no $fuzzy (build the fuzzy_cli target)" >&2; exit 2; }
[ -d "$dir" ] || { echo "corpus: no folder $dir" >&2; exit 2; }
export CORPUS_FUZZY="$fuzzy" CORPUS_DIR="$dir"
export CORPUS_DETAILS="${CORPUS_DETAILS:-${TMPDIR:-/tmp}/corpus-details.txt}"
exec /usr/bin/python3 - <<'PY'
import concurrent.futures, hashlib, json, math, os, random, re, shutil, subprocess, tempfile, time

FUZZY = os.environ["CORPUS_FUZZY"]
DIR = os.environ["CORPUS_DIR"]
DETAILS = os.environ["CORPUS_DETAILS"]
JOBS = int(os.environ.get("CORPUS_JOBS", "2"))
POINTS = int(os.environ.get("CORPUS_POINTS", "64"))
FORMATS = ["fis", "fcl", "fll", "ini", "json", "xml"]
TOL = 1e-9
TMP = tempfile.mkdtemp(prefix="corpus-")
OCTAVE_SECONDS = {}
# Octave's evalfis is slow on large engines (minutes for an ANFIS one): a file whose first 8 points
# take more than this share of CORPUS_OCTAVE_SECONDS is compared on those 8 points only.
OCTAVE_BUDGET = float(os.environ.get("CORPUS_OCTAVE_SECONDS", "10"))


def run(args, timeout=60):
    try:
        p = subprocess.run(args, capture_output=True, timeout=timeout)
        return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        return 124, "", "timeout after %d s" % timeout


def first_error(text):
    for line in text.splitlines():
        if "error:" in line:
            return line.split("error:", 1)[1].strip()
    lines = [l for l in text.splitlines() if l.strip()]
    return lines[0].strip() if lines else "(no message)"


def unquote(name):
    # The writers' quoted form of a name: 'far left' with '' for a quote (fuzzy::rule_name).
    if len(name) >= 2 and name[0] == "'" and name[-1] == "'":
        return name[1:-1].replace("''", "'")
    return name


def inputs_of(json_path):
    with open(json_path, encoding="utf-8", errors="surrogateescape") as f:
        d = json.load(f)
    out = []
    for key, value in d.items():
        if key.startswith("input "):
            lo, hi = (float(v) for v in value["range"].split())
            out.append((unquote(key[len("input "):]), lo, hi))
    return out


def points_for(path, inputs):
    rng = random.Random(int(hashlib.sha256(os.path.basename(path).encode()).hexdigest()[:16], 16))
    rows = [[(lo + hi) / 2 for _, lo, hi in inputs]]
    while len(rows) < POINTS:
        rows.append([lo + (hi - lo) * rng.random() for _, lo, hi in inputs])
    return rows


def write_csv(path, inputs, rows):
    def cell(name):
        return '"' + name + '"' if any(c in name for c in ', "') or name != name.strip() else name
    with open(path, "w", encoding="utf-8", errors="surrogateescape") as f:
        f.write(",".join(cell(n) for n, _, _ in inputs) + "\n")
        for r in rows:
            f.write(",".join(repr(v) for v in r) + "\n")


def outputs(csv_text, n_inputs):
    lines = [l for l in csv_text.splitlines() if l.strip()]
    return [l.split(",")[n_inputs:] for l in lines[1:]]


def is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def close(a, b):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= TOL * max(1.0, abs(a), abs(b))


def compare_peer(ours, theirs):
    """Largest relative difference, or None when the shapes differ."""
    if len(ours) != len(theirs) or any(len(a) != len(b) for a, b in zip(ours, theirs)):
        return None, "shape %dx%d vs %dx%d" % (len(ours), len(ours[0]) if ours else 0,
                                               len(theirs), len(theirs[0]) if theirs else 0)
    worst, where = 0.0, ""
    for i, (ra, rb) in enumerate(zip(ours, theirs)):
        for j, (a, b) in enumerate(zip(ra, rb)):
            a, b = float(a), float(b)
            if close(a, b):
                continue
            d = math.inf if (math.isnan(a) or math.isnan(b)) else abs(a - b) / max(1.0, abs(b))
            if d >= worst:
                worst, where = d, "row %d output %d: ours %r, peer's %r" % (i + 1, j + 1, a, b)
    return worst, where


def octave_eval(jobs):
    """jobs: [(fis, points.csv, out.csv)]; Octave's readfis + evalfis, CORPUS_JOBS processes."""
    if not jobs or shutil.which("octave-cli") is None:
        return {}
    chunks = [jobs[i::JOBS] for i in range(JOBS)]
    with concurrent.futures.ThreadPoolExecutor(JOBS) as pool:
        list(pool.map(octave_run, range(JOBS), chunks))
    return octave_results(jobs)


def octave_run(index, jobs):
    script = os.path.join(TMP, "octave_corpus_%d.m" % index)
    with open(script, "w") as m:
        m.write("pkg load fuzzy-logic-toolkit\nOCTAVE_BUDGET = %g;\n" % OCTAVE_BUDGET)
        for fis, pts, out in jobs:
            q = lambda s: "'" + s.replace("'", "''") + "'"
            m.write("tic;\ntry\n  fis = readfis(%s);\n  x = dlmread(%s, ',', 1, 0);\n"
                    "  y = evalfis(x(1:8, :), fis);\n"
                    "  if toc < OCTAVE_BUDGET * 8 / rows(x)\n    y = [y; evalfis(x(9:end, :), fis)];\n  end\n"
                    "  f = fopen(%s, 'w');\n"
                    "  for i = 1:rows(y)\n    s = sprintf('%%.17g,', y(i, :)); fprintf(f, '%%s\\n', s(1:end-1));\n  end\n"
                    "  fclose(f);\ncatch err\n  f = fopen(%s, 'w'); fprintf(f, 'error: %%s\\n', err.message); fclose(f);\nend\n"
                    "f = fopen(%s, 'w'); fprintf(f, '%%.1f', toc); fclose(f);\n"
                    % (q(fis), q(pts), q(out), q(out + ".err"), q(out + ".seconds")))
    run(["octave-cli", "--quiet", "--no-gui", script], timeout=1800)


def octave_results(jobs):
    result = {}
    for fis, pts, out in jobs:
        if os.path.exists(out):
            with open(out) as f:
                result[fis] = ("ok", [l.split(",") for l in f.read().splitlines() if l])
        elif os.path.exists(out + ".err"):
            with open(out + ".err", errors="replace") as f:
                result[fis] = ("error", f.read().strip().replace("\n", " "))
        else:
            result[fis] = ("error", "octave wrote nothing")
        if os.path.exists(out + ".seconds"):
            with open(out + ".seconds") as f:
                OCTAVE_SECONDS[fis] = float(f.read() or 0)
    return result


def fuzzylite_eval(path, fmt, rows, work):
    """fuzzylite 6.0's command line: it imports .fll, .fis and .fcl (its own FCL reader)."""
    if shutil.which("fuzzylite") is None:
        return "error", "fuzzylite not installed"
    pts = os.path.join(work, "points.fld")
    with open(pts, "w") as f:   # no header: the columns are the inputs in the file's order
        for r in rows:
            f.write(" ".join(repr(v) for v in r) + "\n")
    rc, out, err = run(["fuzzylite", "-i", path, "-if", fmt, "-of", "fld", "-d", pts, "-decimals", "17",
                        "-dheader", "false", "-dinputs", "false"])
    lines = [l.split() for l in out.splitlines() if l.strip() and not l.startswith("#")]
    lines = [l for l in lines if all(is_number(t) for t in l)]   # not its [warning] lines
    if rc != 0 or len(lines) != len(rows):
        return "error", first_error(err + out)
    return "ok", lines


def process(path):
    fmt = path.rsplit(".", 1)[-1].lower()
    work = tempfile.mkdtemp(dir=TMP)
    r = {"file": os.path.relpath(path, DIR), "fmt": fmt, "loads": False, "dialect": "", "notes": 0,
         "ok": 0, "refused": 0, "changed": 0, "renamed": 0, "peers": {}, "details": []}
    rc, out, err = run([FUZZY, "check", path])
    if rc != 0:
        r["details"].append("does not load: " + first_error(err))
        return r
    r["loads"] = True
    r["summary"] = out
    m = re.search(r", read as (.*)$", out.splitlines()[0] if out else "")
    r["dialect"] = m.group(1) if m else ""
    r["notes"] = err.count("[-Wreading]")
    spec = os.path.join(work, "spec.json")
    rc, _, err = run([FUZZY, "convert", path, spec])
    if rc == 0:
        inputs = inputs_of(spec)
    else:
        # No JSON form: the names and ranges `fuzzy check` prints (6 digits), points kept inside.
        inputs = []
        for line in out.splitlines():
            m = re.match(r"^  input  (.+) on \[([^,]+), ([^\]]+)\], ", line)
            if m:
                lo, hi = float(m.group(2)), float(m.group(3))
                inputs.append((m.group(1), lo + 1e-6 * (hi - lo), hi - 1e-6 * (hi - lo)))
    rows = points_for(path, inputs)
    pts = os.path.join(work, "points.csv")
    write_csv(pts, inputs, rows)
    rc, base, err = run([FUZZY, "eval", path, pts])
    if rc != 0:
        r["details"].append("eval fails: " + first_error(err))
        return r
    r["points"], r["inputs"], r["work"] = pts, inputs, work
    n = len(inputs)
    for target in FORMATS:
        if target == fmt:
            continue
        conv = os.path.join(work, "conv." + target)
        back = os.path.join(work, "back_%s.%s" % (target, fmt))
        rc, _, err = run([FUZZY, "convert", path, conv])
        if rc != 0:
            r["refused"] += 1
            r["details"].append("to .%s refused: %s" % (target, first_error(err)))
            continue
        rc, _, err = run([FUZZY, "convert", conv, back])
        if rc != 0:
            r["refused"] += 1
            r["details"].append(".%s back to .%s refused: %s" % (target, fmt, first_error(err)))
            continue
        changed, renamed = [], []
        for label, f in (("." + target, conv), (".%s and back" % target, back)):
            rc, got, err = run([FUZZY, "eval", f, pts])
            if rc != 0:
                changed.append("%s: eval fails: %s" % (label, first_error(err)))
            else:
                a, b = outputs(base, n), outputs(got, n)
                if a != b:
                    diff = next(("row %d: %s vs %s" % (i + 1, x, y) for i, (x, y) in enumerate(zip(a, b))
                                 if x != y), "%d rows vs %d" % (len(a), len(b)))
                    changed.append("%s changes results (%s)" % (label, diff))
                elif got.splitlines()[0] != base.splitlines()[0]:
                    renamed.append("%s renames the columns: %s -> %s" % (label, base.splitlines()[0][:200],
                                                                        got.splitlines()[0][:200]))
        if changed:
            r["changed"] += 1
            r["details"].extend(changed)
        else:
            r["ok"] += 1
        if renamed:
            r["renamed"] += 1
            r["details"].extend(renamed)
    status, peer = fuzzylite_eval(path, fmt, rows, work)
    r["peers"]["fuzzylite"] = compare_with(r, "fuzzylite", status, peer, path, pts, n)
    return r


def compare_with(r, name, status, peer, path, pts, n):
    if status != "ok":
        r["details"].append("%s does not evaluate it: %s" % (name, peer))
        return "n/a"
    compat = {"fuzzylite": "fuzzylite", "Octave": "octave"}[name]
    rc, ours, err = run([FUZZY, "eval", path, pts, "--compat", compat])
    if rc != 0:
        r["details"].append("--compat %s eval fails: %s" % (compat, first_error(err)))
        return "OURS FAILS"
    ours = outputs(ours, n)
    if name == "Octave" and 0 < len(peer) < len(ours):
        r["details"].append("Octave compared on the first %d points only (its time budget)" % len(peer))
        ours = ours[:len(peer)]
    if all(math.isnan(float(v)) for row in peer for v in row) and \
            not all(math.isnan(float(v)) for row in ours for v in row):
        r["details"].append("%s gives NaN at every point: it did not evaluate the file" % name)
        return "n/a"
    worst, where = compare_peer(ours, peer)
    if worst is not None and worst > 0 and name == "Octave" and "defuzzifier bisector" in r["summary"]:
        # The toolkit's bisector returns a sample index, not a position (docs/defuzzification.md).
        r["details"].append("Octave differs by design (its bisector is a sample index): " + where)
        return "by design"
    if worst is None or worst > 0:
        r["details"].append("%s disagrees with --compat %s: %s" % (name, compat, where))
        return "DISAGREES"
    return "agrees"


files = sorted(os.path.join(dp, f) for dp, _, fs in os.walk(DIR) for f in fs
               if f.rsplit(".", 1)[-1].lower() in ("fis", "fcl", "fll"))
start = time.monotonic()
with concurrent.futures.ThreadPoolExecutor(JOBS) as pool:
    results = list(pool.map(process, files))
files_seconds = time.monotonic() - start

octave_jobs = [(os.path.join(DIR, r["file"]), r["points"], os.path.join(r["work"], "octave.csv"))
               for r in results if r["fmt"] == "fis" and "points" in r]
octave = octave_eval(octave_jobs)
peers_seconds = time.monotonic() - start - files_seconds
for r in results:
    path = os.path.join(DIR, r["file"])
    if path in octave:
        status, peer = octave[path]
        r["peers"]["Octave"] = compare_with(r, "Octave", status, peer, path, r["points"], len(r["inputs"]))
        if OCTAVE_SECONDS.get(path, 0) >= 10:
            r["details"].append("Octave took %.0f s" % OCTAVE_SECONDS[path])

width = max([len(r["file"]) for r in results] + [4])
print("%-*s  %-4s  %-5s  %-22s  %5s  %-20s  %s" % (width, "file", "fmt", "loads", "dialect", "notes",
                                                    "round trips ok/ref/chg", "peer"))
for r in results:
    print("%-*s  %-4s  %-5s  %-22s  %5d  %-20s  %s" % (
        width, r["file"], r["fmt"], "yes" if r["loads"] else "NO", r["dialect"] or "-", r["notes"],
        "%d/%d/%d" % (r["ok"], r["refused"], r["changed"]),
        "; ".join("%s %s" % kv for kv in sorted(r["peers"].items(), reverse=True)) or "-"))
with open(DETAILS, "w", encoding="utf-8") as f:
    for r in results:
        for d in r["details"]:
            f.write("%s: %s\n" % (r["file"], d))
for fmt in ("fis", "fcl", "fll"):
    rs = [r for r in results if r["fmt"] == fmt]
    if not rs:
        continue
    line = "%s: %d of %d load; round trips %d ok, %d refused, %d changed (%d ok ones rename columns)" % (
        fmt, sum(r["loads"] for r in rs), len(rs), sum(r["ok"] for r in rs),
        sum(r["refused"] for r in rs), sum(r["changed"] for r in rs), sum(r["renamed"] for r in rs))
    for peer in ("Octave", "fuzzylite"):
        got = [r["peers"][peer] for r in rs if peer in r["peers"]]
        if got:
            line += "; %s agrees on %d, disagrees on %d, differs by design on %d, does not evaluate %d" % (
                peer, got.count("agrees"), got.count("DISAGREES") + got.count("OURS FAILS"),
                got.count("by design"), got.count("n/a"))
    print(line)
print("details: %s; %.0f s for the files, %.0f s for Octave" % (DETAILS, files_seconds, peers_seconds))
shutil.rmtree(TMP, ignore_errors=True)
PY
