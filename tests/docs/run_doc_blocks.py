#!/usr/bin/env python3
"""Runs the shell blocks of Markdown files in a scratch copy of the source tree, so that every
command the README and the docs show can be pasted and run as it stands.

    run_doc_blocks.py --source SRC --build BUILD --scratch DIR README.md docs/cli.md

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

Other blocks (INI, CMake, rule tables, synopses) are not run. A block right after the HTML comment
`<!-- docs-test: skip: REASON -->` is not run either: set-up commands, the test command itself,
and runs too long for the test suite. The scratch copy has `build` linked to BUILD, and BUILD/apps
first on the PATH, so both `build/apps/fuzzy` and `fuzzy` name the built program.

Exit status 0 when every block ran as shown, 1 otherwise (each failure is printed with its file
and line).
"""
import argparse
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
    ap.add_argument("files", nargs="+", help="Markdown files, relative to the source tree")
    a = ap.parse_args()
    scratch_copy(a.source, a.scratch, a.build)
    env = dict(os.environ)
    env["PATH"] = os.path.join(os.path.realpath(a.build), "apps") + os.pathsep + env.get("PATH", "")
    env["LC_ALL"] = "C.UTF-8"
    failures, ran, left_out = [], 0, 0
    for name in a.files:
        for start, info, body, reason in blocks(os.path.join(a.source, name)):
            transcript = any(line.startswith("$ ") for line in body)
            program = info == "cpp" and any("int main(" in line for line in body)
            if not transcript and not program and info not in ("sh", "bash"):
                continue
            if reason is not None:
                print(f"{name}:{start}: not run ({reason})")
                left_out += 1
                continue
            if program:
                found = run_program(body, start, name, a.scratch, env, a.cxx, os.path.realpath(a.source),
                                    os.path.realpath(a.build))
            else:
                found = (run_transcript if transcript else run_script)(body, start, name, a.scratch, env)
            ran += 1
            print(f"{name}:{start}: {'FAILED' if found else 'ok'}")
            failures += found
    for f in failures:
        print(f, file=sys.stderr)
    print(f"{ran} blocks run, {len(failures)} failures, {left_out} marked not to run")
    return 1 if failures or ran == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
