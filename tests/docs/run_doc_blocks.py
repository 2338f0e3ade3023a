#!/usr/bin/env python3
"""Runs the shell blocks of Markdown files in a scratch copy of the source tree, so that every
command the README and the docs show can be pasted and run as it stands.

    run_doc_blocks.py --source SRC --build BUILD --scratch DIR [--python PY] README.md docs/cli.md

Two kinds of fenced block are run, in file order, from the root of the scratch copy (so files
that one block writes are there for the next):

- a transcript: a block with lines starting with "$ ". Each such command is run by bash, and what
  it prints (standard output and standard error) must be the lines that follow it up to the next
  "$ " line or the end of the block. The two streams may interleave in any order (a program's
  stdout is buffered and its stderr is not), but each must appear in the order shown. A line
  "..." stands for any number of lines.
- a script: a block whose info string is `sh` or `bash` and that has no "$ " line. It is run with
  `bash -e -o pipefail` and must exit with 0; its output is not compared.

- a program: a `cpp` block with a `main`. It is compiled with --cxx against the engine (the
  source tree's fuzzy/include, BUILD/fuzzy/libfuzzy.a), run from the scratch root, and must exit
  with 0.

- Python: a `python` (or `py`) block. The blocks of one Markdown file run after its other blocks,
  in order, in one interpreter (PY, from the scratch root, PYTHONPATH=BUILD/python), sharing one namespace like the
  cells of a notebook, so a later block may use what an earlier one defined. A block without ">>> "
  lines is executed and must not raise; a block with them is a doctest (the lines after each
  ">>> " / "... " are the expected output, compared as doctest does, with ELLIPSIS on). Each block
  is reported on its own; one that fails leaves the namespace as it was when it stopped.

Other blocks (INI, CMake, rule tables, synopses) are not run. A block right after the HTML comment
`<!-- docs-test: skip: REASON -->` is not run either: set-up commands, the test command itself,
and runs too long for the test suite. The scratch copy has `build` linked to BUILD, and BUILD/apps
first on the PATH, so both `build/apps/fuzzy` and `fuzzy` name the built program; with --python
(the interpreter the module was built for) `python3` names PY as well, first on the PATH. Without
--python (the module not built), the Python blocks and every block that names `build/python` are
not run and are counted as marked not to run.

Exit status 0 when every block ran as shown, 1 otherwise (each failure is printed with its file
and line).
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

LEFT_OUT = re.compile(r"^<!--\s*docs-test:\s*skip:\s*(.*?)\s*-->\s*$")
FENCE = re.compile(r"^(```+|~~~+)\s*([A-Za-z0-9_+-]*)")


def blocks(path):
    """(first line number of the body, info, body lines, why it is left out or None) per fenced block."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    out = []
    i = 0
    previous = ""
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            if lines[i].strip():
                previous = lines[i]
            i += 1
            continue
        fence, info = m.group(1), m.group(2)
        left_out = LEFT_OUT.match(previous)
        body_start = i + 2
        j = i + 1
        while j < len(lines) and not lines[j].startswith(fence):
            j += 1
        out.append((body_start, info, lines[i + 1:j], left_out.group(1) if left_out else None))
        previous = ""
        i = j + 1
    return out


def interleaves(expected, out, err):
    """Whether `expected` is an interleaving of `out` and `err` ("..." matches any run of lines)."""
    memo = {}

    def go(e, o, r):
        key = (e, o, r)
        if key in memo:
            return memo[key]
        if e == len(expected):
            result = o == len(out) and r == len(err)
        elif expected[e] == "...":
            result = go(e + 1, o, r) or (o < len(out) and go(e, o + 1, r)) or (r < len(err) and go(e, o, r + 1))
        else:
            result = (o < len(out) and out[o] == expected[e] and go(e + 1, o + 1, r)) or (
                r < len(err) and err[r] == expected[e] and go(e + 1, o, r + 1))
        memo[key] = result
        return result

    sys.setrecursionlimit(100000)
    return go(0, 0, 0)


def output_lines(text):
    lines = [line.rstrip() for line in text.split("\n")]
    while lines and lines[-1] == "":
        lines.pop()
    return lines


def run_transcript(body, start, where, cwd, env):
    failures = []
    commands = []  # (line number, command, expected lines)
    for k, line in enumerate(body):
        if line.startswith("$ "):
            commands.append((start + k, line[2:], []))
        elif commands:
            commands[-1][2].append(line.rstrip())
    for number, command, expected in commands:
        while expected and expected[-1] == "":
            expected.pop()
        p = subprocess.run(["bash", "-c", command], cwd=cwd, env=env, capture_output=True, text=True,
                           errors="replace", timeout=600)
        out, err = output_lines(p.stdout), output_lines(p.stderr)
        if not interleaves(expected, out, err):
            shown = "\n".join("    " + s for s in expected)
            got = "\n".join("    " + s for s in out + (["  (stderr:)"] + err if err else []))
            failures.append(f"{where}:{number}: `{command}` printed\n{got}\n  where the docs show\n{shown}")
    return failures


def run_script(body, start, where, cwd, env):
    script = "\n".join(body)
    p = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", script], cwd=cwd, env=env, capture_output=True,
                       text=True, errors="replace", timeout=1800)
    if p.returncode != 0:
        tail = "\n".join("    " + s for s in output_lines(p.stdout + p.stderr)[-15:])
        return [f"{where}:{start}: the block exited with {p.returncode}\n{tail}"]
    return []


def run_program(body, start, where, cwd, env, cxx, source, build):
    stem = os.path.join(cwd, f"doc_program_{start}")
    with open(stem + ".cpp", "w", encoding="utf-8") as f:
        f.write("\n".join(body) + "\n")
    compile_cmd = [cxx, "-std=c++20", "-I", os.path.join(source, "fuzzy", "include"), stem + ".cpp",
                   os.path.join(build, "fuzzy", "libfuzzy.a"), "-pthread", "-o", stem]
    p = subprocess.run(compile_cmd, capture_output=True, text=True, errors="replace")
    if p.returncode != 0:
        return [f"{where}:{start}: the program does not compile\n{p.stderr[-3000:]}"]
    p = subprocess.run([stem], cwd=cwd, env=env, capture_output=True, text=True, errors="replace", timeout=600)
    if p.returncode != 0:
        return [f"{where}:{start}: the program exited with {p.returncode}\n{p.stdout}{p.stderr}"]
    return []


def drive_python(blocks_path, results_path):
    """Runs in the documented interpreter: the blocks of one file, in order, in one namespace."""
    import contextlib
    import doctest
    import io
    import traceback

    with open(blocks_path, encoding="utf-8") as f:
        todo = json.load(f)
    namespace = {"__name__": "__main__"}
    parser = doctest.DocTestParser()
    results = []
    for block in todo:
        text, name, start = block["text"], block["file"], block["line"]
        out = io.StringIO()
        error = None
        if any(line.lstrip().startswith(">>> ") for line in text.split("\n")):
            test = parser.get_doctest(text, namespace, f"{name}:{start}", name, start - 1)
            runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
            runner.run(test, out=out.write, clear_globs=False)
            namespace.update(test.globs)  # the DocTest ran on a copy
            if runner.failures:
                error = out.getvalue()
        else:
            try:
                code = compile(text, f"{name}:{start}", "exec")
                with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
                    exec(code, namespace)  # noqa: S102 - running the documentation is the point
            except BaseException:  # noqa: BLE001 - any failure of the block is reported
                error = out.getvalue() + traceback.format_exc()
        results.append(error)
    with open(results_path, "w", encoding="utf-8") as f:
        json.dump(results, f)


def run_python_blocks(todo, name, cwd, env, python):
    """todo: [(start, body)] of one file. Returns [(start, failures)] in the same order."""
    stem = os.path.join(cwd, ".docs-test-" + name.replace("/", "_"))
    with open(stem + ".blocks.json", "w", encoding="utf-8") as f:
        json.dump([{"text": "\n".join(body) + "\n", "file": name, "line": start} for start, body in todo], f)
    if os.path.exists(stem + ".results.json"):
        os.remove(stem + ".results.json")
    p = subprocess.run([python, os.path.abspath(__file__), "--drive-python", stem + ".blocks.json",
                        stem + ".results.json"], cwd=cwd, env=env, capture_output=True, text=True,
                       errors="replace", timeout=1800)
    if p.returncode != 0 or not os.path.exists(stem + ".results.json"):
        tail = "\n".join("    " + s for s in output_lines(p.stdout + p.stderr)[-15:])
        return [(todo[0][0], [f"{name}:{todo[0][0]}: the interpreter exited with {p.returncode}\n{tail}"])]
    with open(stem + ".results.json", encoding="utf-8") as f:
        results = json.load(f)
    return [(start, [f"{name}:{start}: the block failed\n{error}"] if error else [])
            for (start, _), error in zip(todo, results)]


def python_first_on_path(scratch, python):
    """A folder whose `python3` is PY, to put first on the PATH of the blocks."""
    folder = os.path.join(scratch, ".docs-test-bin")
    os.makedirs(folder, exist_ok=True)
    os.symlink(python, os.path.join(folder, "python3"))
    return folder


def scratch_copy(source, scratch, build):
    if os.path.exists(scratch):
        shutil.rmtree(scratch)

    def ignore(directory, names):
        ignored = {".git"}
        for n in names:
            full = os.path.join(directory, n)
            if os.path.isdir(full) and (os.path.exists(os.path.join(full, "CMakeCache.txt")) or n.startswith("build")):
                ignored.add(n)
            elif os.path.realpath(full) == os.path.realpath(build):
                ignored.add(n)
        return ignored

    shutil.copytree(source, scratch, ignore=ignore, symlinks=True)
    os.symlink(os.path.realpath(build), os.path.join(scratch, "build"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--source", required=True)
    ap.add_argument("--build", required=True)
    ap.add_argument("--scratch", required=True)
    ap.add_argument("--cxx", default="c++", help="C++20 compiler for the cpp blocks")
    ap.add_argument("--python", help="the interpreter of the Python module (BUILD/python); without it "
                                     "the blocks that need the module are not run")
    ap.add_argument("files", nargs="+", help="Markdown files, relative to the source tree")
    a = ap.parse_args()
    scratch_copy(a.source, a.scratch, a.build)
    env = dict(os.environ)
    env["PATH"] = os.path.join(os.path.realpath(a.build), "apps") + os.pathsep + env.get("PATH", "")
    if a.python:
        env["PATH"] = python_first_on_path(a.scratch, a.python) + os.pathsep + env["PATH"]
        env["PYTHONPATH"] = os.path.join(os.path.realpath(a.build), "python")
    env["LC_ALL"] = "C.UTF-8"
    failures, ran, left_out = [], 0, 0
    for name in a.files:
        python_blocks = []  # run together after the file's other blocks: [(start, body)]
        for start, info, body, reason in blocks(os.path.join(a.source, name)):
            transcript = any(line.startswith("$ ") for line in body)
            program = info == "cpp" and any("int main(" in line for line in body)
            python = info in ("python", "py")
            if not transcript and not program and not python and info not in ("sh", "bash"):
                continue
            if reason is None and not a.python and (python or any("build/python" in line for line in body)):
                reason = "the Python module is not built: no --python"
            if reason is not None:
                print(f"{name}:{start}: not run ({reason})")
                left_out += 1
                continue
            if python:
                python_blocks.append((start, body))
                continue
            if program:
                found = run_program(body, start, name, a.scratch, env, a.cxx, os.path.realpath(a.source),
                                    os.path.realpath(a.build))
            else:
                found = (run_transcript if transcript else run_script)(body, start, name, a.scratch, env)
            ran += 1
            print(f"{name}:{start}: {'FAILED' if found else 'ok'}")
            failures += found
        if python_blocks:
            for start, found in run_python_blocks(python_blocks, name, a.scratch, env, a.python):
                ran += 1
                print(f"{name}:{start}: {'FAILED' if found else 'ok'} (python)")
                failures += found
    for f in failures:
        print(f, file=sys.stderr)
    print(f"{ran} blocks run, {len(failures)} failures, {left_out} marked not to run")
    return 1 if failures or ran == 0 else 0


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--drive-python":
        sys.exit(drive_python(sys.argv[2], sys.argv[3]))
    sys.exit(main())
