#!/usr/bin/env python3
"""Runs every bad input of verification/testdata/ through its program and checks the outcome.

Each file starts with comment lines that say how to run it and what must happen:
  # expect: MESSAGE     the one line on stderr after "PROGRAM: "; a MESSAGE starting with ':'
                        follows the file's path (FILE:LINE: key 'a.b': ...); one ending in a
                        space is a prefix; {testdata} stands for this file's folder
  # status: N           the exit status (default 2, bad input); with 0 or 1 (the case ran and
                        a run failed) MESSAGE is part of a line, e.g. the failed run's reason
  # command: ARGS       the command, split like a shell (default: verify --case {file});
                        {file} is this file, {testdata} its folder, {out} a fresh folder
verify always gets --out {out} --no-report --jobs 1 unless the command names --out.

  check_bad_inputs.py --bin DIR TESTDATA            check every file (exit 1 on a mismatch)
  check_bad_inputs.py --bin DIR --classify TESTDATA count outcomes without expectations:
      clear (exit 2 or 3, one line naming its input), refused (exit 1, the run failed at once
      with the expected reason), crash (a signal or an abort), hang (over the timeout), silent
      (exit 0 or 1 otherwise), unclear (anything else)
"""
import argparse
import os
import shlex
import subprocess
import sys
import tempfile

TIMEOUT_S = 60


def header(path):
    """The `# key: value` lines at the top of a file."""
    out = {}
    with open(path, "rb") as f:
        for raw in f:
            line = raw.decode("utf-8", "replace").rstrip("\n")
            if not line.startswith("# ") or ": " not in line:
                break
            key, value = line[2:].split(": ", 1)
            if key not in ("expect", "status", "command"):
                break
            out[key] = value
    return out


def command_of(path, fields, bindir, out):
    text = fields.get("command", "verify --case {file}")
    args = [a.format(file=path, testdata=os.path.dirname(path), out=out)
            for a in shlex.split(text)]
    program = args[0]
    if program == "verify" and "--out" not in args:
        args += ["--out", out, "--no-report", "--jobs", "1"]
    return [os.path.join(bindir, program)] + args[1:], program


def run(path, bindir):
    fields = header(path)
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        args, program = command_of(path, fields, bindir, out)
        env = dict(os.environ, OMP_WAIT_POLICY="passive")
        try:
            # In a fresh folder: an input that writes where it should not writes there.
            p = subprocess.run(args, capture_output=True, timeout=TIMEOUT_S, env=env, cwd=tmp)
        except subprocess.TimeoutExpired:
            return fields, program, None, ""
        return fields, program, p.returncode, p.stderr.decode("utf-8", "replace")


def expected_line(path, fields, program):
    message = fields["expect"].replace("{testdata}", os.path.dirname(path))
    if message.startswith(":"):
        message = path + message
    return program + ": " + message


def check(path, bindir):
    """None when the file's expectation holds, else what went wrong."""
    fields, program, status, err = run(path, bindir)
    if "expect" not in fields:
        return "no '# expect:' line"
    if status is None:
        return f"no exit within {TIMEOUT_S} s"
    want_status = int(fields.get("status", "2"))
    if status != want_status:
        return f"exit status {status}, expected {want_status}; stderr: {err!r}"
    lines = err.splitlines()
    if want_status in (0, 1):  # the runs went ahead: a run's reason must say it
        found = any(fields["expect"] in line for line in lines)
        return None if found else f"no stderr line contains {fields['expect']!r}: {err!r}"
    if len(lines) != 1:
        return f"{len(lines)} lines on stderr, expected one: {err!r}"
    want = expected_line(path, fields, program)
    ok = lines[0].startswith(want) if want.endswith(" ") else lines[0] == want
    return None if ok else f"stderr\n  {lines[0]!r}\nexpected\n  {want!r}"


def classify(path, bindir):
    fields, program, status, err = run(path, bindir)
    lines = err.splitlines()
    if status is None:
        return "hang"
    if status < 0 or status in (134, 136, 139):
        return "crash"
    if status == 1 and any(fields.get("expect", "?") in line for line in lines):
        return "refused"  # the case ran and the run failed at once with its reason
    if status in (0, 1):
        return "silent"
    if status in (2, 3) and len(lines) == 1 and lines[0].startswith(program + ": "):
        return "clear"
    return "unclear"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True, help="folder with the verify and hydro programs")
    ap.add_argument("--classify", action="store_true")
    ap.add_argument("testdata")
    a = ap.parse_args()
    a.bin, a.testdata = os.path.abspath(a.bin), os.path.abspath(a.testdata)
    files = sorted(os.path.join(a.testdata, f) for f in os.listdir(a.testdata)
                   if f != "valid.toml" and not os.path.isdir(os.path.join(a.testdata, f)))
    if a.classify:
        counts = {}
        for f in files:
            kind = classify(f, a.bin)
            counts[kind] = counts.get(kind, 0) + 1
            print(f"{kind:8} {os.path.basename(f)}")
        print("tried", len(files), " ".join(f"{k} {v}" for k, v in sorted(counts.items())))
        return 0
    failed = 0
    for f in files:
        problem = check(f, a.bin)
        if problem:
            failed += 1
            print(f"FAIL {os.path.basename(f)}: {problem}")
    print(f"{len(files) - failed} of {len(files)} bad inputs give their documented exit status "
          "and one-line message")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
