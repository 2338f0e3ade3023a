"""The code generator's full matrix (docs/codegen.md, "Embedded targets"), run by
scripts/codegen-matrix.sh: every engine among rules/, tests/data/ and the installed peers' examples
x scalar type (double, float, q15, q31) x compiler (gcc, clang) x ARM target (Cortex-M4F; Cortex-M0
for q15 and q31). For each pair (engine, scalar) it

  1. generates NAME.h / NAME.c with `fuzzy codegen` (a refusal is recorded with its reason);
  2. compiles NAME.c with the strict flags (-std=c99 -pedantic -Wall -Wextra -Wconversion -Werror)
     with gcc and clang: a warning is a failure;
  3. builds the codegen tests' driver (tests/codegen/driver.c) on the host and runs it on seeded
     points (uniform in the input box widened by 10% on each side, so clamping is exercised),
     against `fuzzy eval` (which prints each double so that it reads back to the same bits): in
     double the largest distance in ulps, otherwise the largest |generated - exact| next to the
     bound the header certifies (NAME_ERROR_BOUND);
  4. cross-compiles NAME.c with arm-none-eabi-gcc -Os for each target with -fstack-usage and
     -fcallgraph-info=su, and reports .text / .rodata / .data (arm-none-eabi-size -A, all sections
     of each kind; a .bss, a mutable global, fails the row) and the worst-case stack: the deepest path of stack frames from NAME_evaluate
     through the generated file's functions (the call graph of the .ci file); calls into libgcc's
     soft-float or libm (__aeabi_*, exp) are listed, their own frames are not counted; a call
     through a function pointer (__indirect_call) makes the figure a lower bound (">= N").

Prints a markdown table, and writes it (--md) and a CSV (--csv) where asked.
"""
import argparse
import concurrent.futures
import csv
import glob
import io
import json
import math
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import tempfile

STRICT = "-std=c99 -pedantic -Wall -Wextra -Wconversion -Werror -ffp-contract=off".split()
TARGETS = {
    "m4f": "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -Os".split(),
    "m0": "-mcpu=cortex-m0 -mthumb -Os".split(),
}
SCALARS = ["double", "float", "q15", "q31"]
C_TYPE = {"double": "double", "float": "float", "q15": "int16_t", "q31": "int32_t"}
# the peers' example engines, read where their packages are installed (scripts/peers.sh)
FUZZYLITE = "/usr/share/doc/fuzzylite/examples"
OCTAVE = "/usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6"
# tests/data folders that hold no accepted engines (bad input on purpose, fuzzing seeds, scripts)
SKIP_DATA = ("malformed", "bad_description", "fuzz-regressions", "generate")
ENGINE_EXT = (".ini", ".json", ".xml", ".fis", ".fll", ".fcl")
# at most this many points for an engine (engines.txt: fewer for the slow adaptive integrations)
POINT_CAPS = {}


def run(cmd, cwd=None, stdin=None):
    p = subprocess.run(cmd, cwd=cwd, input=stdin, capture_output=True, text=True, errors="replace")
    return p.returncode, p.stdout, p.stderr


def engine_files(root):
    files = sorted(glob.glob(os.path.join(root, "rules", "**", "*.ini"), recursive=True))
    for f in sorted(glob.glob(os.path.join(root, "tests", "data", "**", "*"), recursive=True)):
        rel = os.path.relpath(f, os.path.join(root, "tests", "data"))
        if f.endswith(ENGINE_EXT) and not rel.startswith(SKIP_DATA) and os.path.isfile(f):
            files.append(f)
    files += sorted(glob.glob(os.path.join(root, "tests", "codegen", "general", "*.ini")))
    listed = os.path.join(root, "tests", "codegen", "general", "engines.txt")
    if os.path.exists(listed):  # the general backend's test list (absolute paths: the peers')
        for line in open(listed):
            if line.strip() and not line.startswith("#"):
                words = line.split()
                path = words[0] if os.path.isabs(words[0]) else os.path.join(root, words[0])
                files.append(path)
                if len(words) > 1:
                    POINT_CAPS[path] = int(words[1])
    if os.path.isdir(FUZZYLITE):
        files += sorted(f for f in glob.glob(os.path.join(FUZZYLITE, "**", "*.fll"), recursive=True)
                        if "/original/" not in f)
    files += sorted(glob.glob(os.path.join(OCTAVE, "*.fis")))
    seen = set()
    return [f for f in files if os.path.isfile(f) and not (f in seen or seen.add(f))]


def label(root, f):
    if f.startswith(root + os.sep):
        return os.path.relpath(f, root)
    if f.startswith(FUZZYLITE):
        return "fuzzylite:" + os.path.relpath(f, FUZZYLITE)
    if f.startswith(OCTAVE):
        return "octave:" + os.path.basename(f)
    return f


def inputs_of(tools, engine, tmp):
    """The inputs (name, lo, hi) of `engine` in its order, from its JSON form (`fuzzy convert`)."""
    path = os.path.join(tmp, "engine.json")
    rc, so, se = run([tools.fuzzy, "convert", engine, path])
    if rc != 0:
        return None
    with open(path, errors="replace") as f:
        spec = json.load(f)
    found = []
    for key, section in spec.items():
        if key.startswith("input "):
            r = section["range"]
            lo, hi = (float(v) for v in (r.split() if isinstance(r, str) else r))
            name = key[len("input "):]
            if len(name) > 1 and name[0] == name[-1] == "'":  # the rule language's quoted spelling
                name = name[1:-1].replace("\\'", "'")
            found.append((name, lo, hi))
    return found


def define(header, suffix):
    m = re.search(r"#define\s+\w+_" + suffix + r"\s+\(?\s*([-+0-9.eEpPxXa-fA-F]+)", header)
    return float.fromhex(m.group(1)) if m and "x" in m.group(1).lower() else (float(m.group(1)) if m else None)


def points_for(ranges, count, seed):
    rng = random.Random(seed)
    rows = []
    for _ in range(count):
        row = []
        for lo, hi in ranges:
            w = hi - lo
            row.append(rng.uniform(lo - 0.1 * w, hi + 0.1 * w))
        rows.append(row)
    return rows


def ulps(a, b):
    if math.isnan(a) or math.isnan(b):
        return 0 if math.isnan(a) and math.isnan(b) else math.inf
    if a == b:
        return 0

    def key(v):
        u = struct.unpack("<q", struct.pack("<d", v))[0]
        return -(u & 0x7FFFFFFFFFFFFFFF) if u < 0 else u
    return abs(key(a) - key(b))


def stack_of(ci_text, root_name):
    """The deepest stack path from `root_name` in a GCC .ci call graph: (bytes, external callees)."""
    own, edges, external = {}, {}, set()
    for m in re.finditer(r'node: \{ title: "([^"]+)" label: "([^"]*)"', ci_text):
        title, lab = m.group(1), m.group(2)
        b = re.search(r"(\d+) bytes", lab)
        if b:
            own[title] = int(b.group(1))
        else:
            external.add(title)
    for m in re.finditer(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"', ci_text):
        edges.setdefault(m.group(1), set()).add(m.group(2))
    calls = set()

    def deepest(node, path):
        if node in path:
            raise ValueError("recursion through " + node)
        if node in external:
            calls.add(node)
            return 0
        return own.get(node, 0) + max((deepest(n, path | {node}) for n in edges.get(node, ())), default=0)
    root = next((t for t in own if t == root_name or t.endswith(":" + root_name)), None)
    if root is None:
        return None, []
    return deepest(root, frozenset()), sorted(calls)


def sizes(size_text):
    kinds = {"text": 0, "rodata": 0, "data": 0, "bss": 0}
    for line in size_text.splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[1].isdigit():
            for k in kinds:
                if parts[0] == "." + k or parts[0].startswith("." + k + "."):
                    kinds[k] += int(parts[1])
    return kinds


class Tools:
    def __init__(self, args):
        self.fuzzy = os.path.join(args.build, "apps", "fuzzy")
        self.driver = os.path.join(args.root, "tests", "codegen", "driver.c")
        self.gcc = shutil.which("gcc")
        self.clang = shutil.which("clang")
        self.arm = shutil.which("arm-none-eabi-gcc")
        self.arm_size = shutil.which("arm-none-eabi-size")
        self.points = args.points


def one_engine(tools, root, engine):
    """The rows of one engine: one per scalar type."""
    rows = []
    tmp = tempfile.mkdtemp(prefix="codegen-matrix-")
    try:
        name = "m"
        ins = inputs_of(tools, engine, tmp)
        if ins is None:
            return []  # not an engine file (a scenario, a tuning file, ...)
        for scalar in SCALARS:
            row = {"engine": label(root, engine), "scalar": scalar}
            rows.append(row)
            out = os.path.join(tmp, scalar)
            os.makedirs(out)
            rc, so, se = run([tools.fuzzy, "codegen", engine, "--out", out, "--name", name, "--scalar", scalar])
            if rc != 0:
                msg = " ".join(se.split()) or "exit %d" % rc
                if "cannot generate" in msg:
                    row["generated"] = "refused: " + msg.split("cannot generate", 1)[1].lstrip(": ")[:200]
                else:
                    row["generated"] = "FAIL: " + msg[:200]
                continue
            row["generated"] = "yes"
            header = open(os.path.join(out, name + ".h"), errors="replace").read()
            c_file = os.path.join(out, name + ".c")
            for cc_name, cc in (("gcc", tools.gcc), ("clang", tools.clang)):
                if cc:
                    rc, so, se = run([cc] + STRICT + ["-O2", "-c", c_file, "-o", os.path.join(out, cc_name + ".o")])
                    row[cc_name] = "clean" if rc == 0 and not se.strip() else "FAIL"
            row.update(check_host(tools, out, name, scalar, header, engine, ins))
            for target, flags in TARGETS.items():
                if tools.arm and (target == "m4f" or scalar in ("q15", "q31")):
                    row.update(arm_build(tools, out, name, target, flags))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return rows


def fixed_format(header):
    """Fixed point: per input (F, qlo, qhi), and the output's F (real = q 2^-F), from the header."""
    ins = [(int(m.group(1)), int(m.group(2)), int(m.group(3)))
           for m in re.finditer(r"input \d+ .*?: F = (-?\d+), range \[(-?\d+), (-?\d+)\]", header)]
    out = re.search(r"output 0 .*?: F = (-?\d+)", header)
    return ins, int(out.group(1)) if out else None


def check_host(tools, out, name, scalar, header, engine, ins):
    n_out = int(re.search(r"#define\s+M_OUTPUTS\s+(\d+)", header).group(1))
    if not ins or not tools.gcc:
        return {"host": "not run"}
    stateful = "m_state" in header
    fixed = scalar in ("q15", "q31")
    npoints = min(tools.points, POINT_CAPS.get(engine, tools.points))
    exe = os.path.join(out, "driver")
    rc, so, se = run([tools.gcc] + STRICT + ["-O2", "-I", out, "-DCG_NAME=m", "-DCG_UPPER=M", "-DCG_T=" + C_TYPE[scalar],
                      "-DCG_STATEFUL=%d" % stateful, os.path.join(out, name + ".c"), tools.driver, "-o", exe, "-lm"])
    if rc != 0:
        return {"host": "driver FAIL"}
    if fixed:
        # integer inputs q in each input's range; the exact value is the engine's at q 2^-F
        fmt, out_frac = fixed_format(header)
        if len(fmt) != len(ins) or out_frac is None:
            return {"host": "no fixed-point format in the header FAIL"}
        rng = random.Random(2016)
        qs = [[rng.randint(lo, hi) for _, lo, hi in fmt] for _ in range(npoints)]
        feed = [[float(q) for q in row] for row in qs]
        pts = [[math.ldexp(q, -f) for q, (f, _, _) in zip(row, fmt)] for row in qs]
    else:
        pts = points_for([(lo, hi) for _, lo, hi in ins], npoints, 2016)
        feed = pts
    text = "\n".join(" ".join(v.hex() for v in row) for row in feed) + "\n"
    rc, so, se = run([exe], stdin=text)
    got = [line.split() for line in so.splitlines()]
    csv_text = ",".join(n for n, _, _ in ins) + "\n" + "\n".join(",".join(repr(v) for v in row) for row in pts) + "\n"
    rc2, so2, se2 = run([tools.fuzzy, "eval", engine, "-"], stdin=csv_text)
    want = list(csv.reader(io.StringIO(so2)))[1:]
    if rc != 0 or len(got) != len(pts) or len(want) != len(pts):
        return {"host": "run FAIL"}
    worst, status_differs = 0.0, 0
    bound = define(header, "ERROR_BOUND")
    for g, w in zip(got, want):
        gv = [float.fromhex(x) for x in g[1:]]
        if fixed:
            gv = [math.ldexp(v, -out_frac) for v in gv]
        wv = [float(x) for x in w[len(ins):]]
        if len(gv) != n_out or len(wv) != n_out:
            return {"host": "run FAIL"}
        for a, b in zip(gv, wv):
            if math.isnan(b) and g[0] != "0":
                continue  # NaN in, NaN (or the fixed-point NaN code) out, with the status
            if math.isnan(a) != math.isnan(b):
                status_differs += 1
            elif not math.isnan(a):
                worst = max(worst, ulps(a, b) if scalar == "double" else abs(a - b))
    r = {"points": len(pts), "host_ns": host_time(tools, out, name, scalar, stateful, text)}
    if scalar == "double":
        r["host"] = "%d ulp" % worst if not math.isinf(worst) else "FAIL"
    else:
        r["host"] = "%.3g" % worst
        r["bound"] = "%.3g" % bound if bound is not None else "?"
        if bound is None or worst > bound:
            r["host"] += " FAIL"
    if status_differs:
        r["host"] += " (%d NaN mismatches) FAIL" % status_differs
    return r


def host_time(tools, out, name, scalar, stateful, text):
    """Processor time per NAME_evaluate call on the host (gcc -O2), the best of three runs of the
    driver's timing mode over the same rows; "" when it cannot be measured."""
    exe = os.path.join(out, "driver_time")
    rc, so, se = run([tools.gcc] + STRICT + ["-O2", "-I", out, "-DCG_NAME=m", "-DCG_UPPER=M", "-DCG_T=" + C_TYPE[scalar],
                      "-DCG_STATEFUL=%d" % stateful, "-DCG_TIME=1", os.path.join(out, name + ".c"), tools.driver,
                      "-o", exe, "-lm"])
    if rc != 0:
        return "FAIL"
    best = None
    for _ in range(3):
        rc, so, se = run([exe], stdin=text)
        m = re.match(r"ns_per_call ([0-9.]+)", so)
        if rc != 0 or not m:
            return "FAIL"
        best = float(m.group(1)) if best is None else min(best, float(m.group(1)))
    return "%.1f" % best


def arm_build(tools, out, name, target, flags):
    d = os.path.join(out, target)
    os.makedirs(d, exist_ok=True)
    rc, so, se = run([tools.arm] + STRICT + flags + ["-fstack-usage", "-fcallgraph-info=su", "-c",
                     os.path.join(out, name + ".c"), "-o", os.path.join(d, name + ".o")], cwd=d)
    if rc != 0 or se.strip():
        return {target: "FAIL"}
    rc, so, se = run([tools.arm_size, "-A", os.path.join(d, name + ".o")])
    s = sizes(so)
    ci = open(os.path.join(d, name + ".ci"), errors="replace").read()
    try:
        depth, calls = stack_of(ci, name + "_evaluate")
        stack = "?" if depth is None else str(depth)
        if "__indirect_call" in calls:  # GCC cannot follow a call through a pointer: a lower bound
            stack = ">= " + stack
    except ValueError as e:
        stack, calls = "unbounded (%s)" % e, []
    if s["bss"]:  # a mutable global: the generated code must be reentrant
        return {target: "FAIL: .bss %d bytes" % s["bss"]}
    return {target + "_text": s["text"], target + "_rodata": s["rodata"], target + "_data": s["data"],
            target + "_stack": stack, target + "_calls": runtime_calls(calls)}


def runtime_calls(calls):
    """The run-time routines called, in short: libgcc's soft double / float / 64-bit integer
    helpers by kind, any other function (memset, exp, ...) by name."""
    kinds = {"__aeabi_d": "soft-double", "__aeabi_f": "soft-float", "__aeabi_l": "int64", "__aeabi_ui": "div",
             "__aeabi_i": "div"}
    out = []
    for c in calls:
        kind = next((k for p, k in kinds.items() if c.startswith(p)), c)
        if kind not in out:
            out.append(kind)
    return " ".join(out)


def guarded(tools, root, engine):
    """one_engine, with an exception (a bug of this script or an unexpected output) as a failed row."""
    try:
        return one_engine(tools, root, engine)
    except Exception as e:  # noqa: BLE001 - reported in the table, the run goes on
        return [{"engine": label(root, engine), "scalar": "-", "generated": "FAIL: script error %r" % e}]


COLUMNS = ["engine", "scalar", "generated", "gcc", "clang", "points", "host", "bound", "host_ns",
           "m4f_text", "m4f_rodata", "m4f_data", "m4f_stack", "m4f_calls",
           "m0_text", "m0_rodata", "m0_data", "m0_stack", "m0_calls"]


def markdown(rows):
    lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    for r in rows:
        lines.append("| " + " | ".join(str(r.get(c, "")).replace("|", "\\|") for c in COLUMNS) + " |")
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("build")
    p.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    p.add_argument("--md")
    p.add_argument("--csv")
    p.add_argument("--points", type=int, default=10000)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--only", help="a regular expression: only the engines whose label matches")
    args = p.parse_args()
    tools = Tools(args)
    if not os.path.exists(tools.fuzzy):
        sys.exit("codegen-matrix: %s not found (build the fuzzy CLI first)" % tools.fuzzy)
    files = [f for f in engine_files(args.root) if not args.only or re.search(args.only, label(args.root, f))]
    rows = []
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for f, result in zip(files, pool.map(lambda f: guarded(tools, args.root, f), files)):
            print("codegen-matrix: %s: %d rows" % (label(args.root, f), len(result)), file=sys.stderr, flush=True)
            rows += result
    table = markdown(rows)
    sys.stdout.write(table)
    if args.md:
        open(args.md, "w").write(table)
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, COLUMNS, extrasaction="ignore")
            w.writeheader()
            w.writerows(rows)
    failed = [r for r in rows if "FAIL" in " ".join(str(v) for v in r.values())]
    print("codegen-matrix: %d engine files, %d rows, %d failing" % (len(files), len(rows), len(failed)),
          file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
