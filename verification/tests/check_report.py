#!/usr/bin/env python3
"""`verify --case FAMILY` with its reports (reports/make_report.py), as the main job runs it:

- every member gets report.md and report.html; every figure report.md links is a PNG on
  disk, and report.html holds the same images inline (it opens from disk, no network);
- the expectations section says how many of results.json's expectations hold and lists
  each with its verdict;
- every figure fits a laptop screen (2000 x 1400 pixels) and none is left from an earlier
  report; at the main job's sweep (--quick) the fitted orders are one row per method and
  kernel, the stability map is left out with its reason and the cost ratios are one row per
  method;
- the family page has one row per member and scheme, each cell of a scheme's finest
  resolution the status and L1 error that results.json records;
- the dashboard OUT/index.html (and index.md) has one row per case with its verdict, run
  statuses, expectations and report link, every expectation in the HTML, failing cases first;
- verify --baseline against the same results finds no regression, against a baseline whose
  run was twice as accurate flags that run in the log and the report, and with
  --fail-on-regression exits 1;
- in a terminal the progress is one bar redrawn in place with an m:ss ETA, ending at N/N.

  check_report.py VERIFY
"""
import base64
import html
import json
import os
import pty
import re
import struct
import subprocess
import sys
import tempfile

PNG = b"\x89PNG\r\n\x1a\n"
REPORT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "reports",
                      "make_report.py")
failures = []
ENV = dict(os.environ, OMP_WAIT_POLICY="passive")


def check(condition, what):
    print("ok  " if condition else "FAIL", what)
    if not condition:
        failures.append(what)


def check_member(folder):
    name = os.path.basename(folder)
    with open(os.path.join(folder, "results.json")) as f:
        res = json.load(f)
    with open(os.path.join(folder, "report.md")) as f:
        md = f.read()
    with open(os.path.join(folder, "report.html")) as f:
        page = f.read()
    check(md.startswith(f"# Case {name}\n"), f"{name}: report.md opens with its case")
    links = re.findall(r"!\[[^]]*\]\(([^)]+)\)", md)
    check(len(links) >= 3, f"{name}: report.md links its figures ({len(links)})")
    inline = re.findall(r'<img src="data:image/png;base64,([^"]+)"', page)
    check(len(inline) == len(links), f"{name}: report.html holds every figure inline")
    for link, data in zip(links, inline):
        with open(os.path.join(folder, link), "rb") as f:
            png = f.read()
        check(png.startswith(PNG) and base64.b64decode(data) == png,
              f"{name}: {link} is a PNG and the page's copy of it")
        width, height = struct.unpack(">II", png[16:24])  # the IHDR chunk
        check(width <= 2000 and height <= 1400, f"{name}: {link} fits a laptop screen ({width} x {height})")
    check(sorted(f for f in os.listdir(folder) if f.endswith(".png")) == sorted(links),
          f"{name}: no figure on disk that the report does not show")
    check(not re.search(r"""(src|href)=["']?(https?:)?//""", page),
          f"{name}: report.html loads nothing from a network")
    expectations = res["expectations"]
    held = sum(e["pass"] for e in expectations)
    check(f"{held} of {len(expectations)} hold." in md,
          f"{name}: the expectations section counts {held} of {len(expectations)}")
    for e in expectations:
        row = f"| {'yes' if e['pass'] else 'NO'} | {e['what']} |"
        check(row in md, f"{name}: expectation listed with its verdict: {e['what']}")
    return res


def scheme_of(r):
    """A family page row's method column: the method, and kernel and eta for particles."""
    return r["method"] + (f" {r['kernel']} eta={r['eta']}" if r.get("eta") is not None else "")


def check_family(folder, members):
    with open(os.path.join(folder, "report.md")) as f:
        md = f.read()
    check(md.startswith(f"# Family {os.path.basename(folder)}"), "family page opens with its name")
    check(os.path.exists(os.path.join(folder, "stability.png")), "family page has its figure")
    rows = [line for line in md.splitlines() if line.startswith("| ") and "---" not in line]
    header = rows[0].strip("| ").split(" | ")
    body = [r.strip("| ").split(" | ") for r in rows[1:]]
    expected_rows = 0
    for res in members:
        field = res["fields"][0]
        finest = {}  # per scheme: particles and grids sweep different resolutions
        for r in res["runs"]:
            finest[scheme_of(r)] = max(finest.get(scheme_of(r), 0), r["resolution"])
        for r in res["runs"]:
            scheme = scheme_of(r)
            if r["resolution"] != finest[scheme]:
                continue
            row = [b for b in body if b[0] == res["case"] and b[1] == scheme]
            cell = row[0][header.index(f"cfl {r['cfl']:g}")] if row else None
            want = (f"ok {r['errors'][field]['L1']:.3g}" if r["status"] == "ok"
                    else r["status"])
            check(cell is not None and cell.startswith(want),
                  f"family page: {res['case']} {scheme} cfl {r['cfl']:g} reads {want!r} ({cell!r})")
        expected_rows += len(finest)
    check(len(body) == expected_rows, f"family page: one row per member and scheme ({len(body)})")


def check_large_sweep(verify, out):
    """The main job's sweep at --quick (hundreds of runs): figures within a laptop screen,
    the fitted orders one row per method and kernel, a stability map left out with its
    reason when one CFL is swept, and the cost ratio table one row per method."""
    p = subprocess.run([verify, "--case", "sod", "--kernels", "all", "--quick", "--jobs", "2",
                        "--out", out], env=ENV, capture_output=True, text=True)
    check(p.returncode == 0, f"sod --kernels all --quick exits 0 ({p.returncode})")
    folder = os.path.join(out, "sod")
    res = check_member(folder)
    with open(os.path.join(folder, "report.md")) as f:
        md = f.read()
    section = md.split("## Fitted orders (L1)")[1].split("\n## ")[0]
    rows = [line for line in section.splitlines() if line.startswith("| ") and "---" not in line][1:]
    groups = {(fit["method"], fit["kernel"] or "") for fit in res["fits"]}
    check(len(rows) == len(groups), f"fitted orders: one row per method and kernel ({len(rows)} for "
          f"{len(groups)}, of {len(res['fits'])} fits)")
    check("No stability map: the sweep has one CFL (0.8)" in md, "one CFL: the stability map left out")
    ratio = md.split("### Cost ratio to the cheapest method at equal error")[1].split("\n#")[0]
    methods = {r["method"] for r in res["runs"]}
    rows = [line for line in ratio.splitlines() if line.startswith("| ") and "---" not in line][1:]
    check(sorted(r.strip("| ").split(" | ")[0] for r in rows) == sorted(methods),
          "cost ratio: one row per method")


def index_rows(out):
    with open(os.path.join(out, "index.md")) as f:
        md = f.read()
    rows = [line.strip("| ").split(" | ") for line in md.splitlines()
            if line.startswith("| ") and "---" not in line]
    return rows[0], rows[1:]


def check_index(out, members):
    """The dashboard: one row per case with its verdict, run statuses, expectations held and
    a link to its report; every expectation of each case in the HTML; failing cases first."""
    header, rows = index_rows(out)
    check([r[0] for r in rows] == [m["case"] for m in members],
          f"dashboard: one row per case ({[r[0] for r in rows]})")
    with open(os.path.join(out, "index.html")) as f:
        page = f.read()
    for res, row in zip(members, rows):
        cell = dict(zip(header, row))
        ex = res["expectations"]
        check(cell["verdict"] == res["verdict"] == "pass"
              and cell["expectations held"] == f"{len(ex)} of {len(ex)}"
              and cell["runs ok / unstable / failed"] == f"{len(res['runs'])} / 0 / 0",
              f"dashboard: {res['case']} reads its verdict, expectations and runs ({row})")
        link = f"{res['case']}/report.html"
        check(f"<a href='{link}'>" in page and os.path.exists(os.path.join(out, link)),
              f"dashboard: links {link}")
        check(all(html.escape(e["what"]) in page for e in ex),
              f"dashboard: every expectation of {res['case']} in the HTML")
    check(not re.search(r"""(src|href)=["']?(https?:)?//""", page),
          "dashboard: loads nothing from a network")
    # A failing case comes first, its failing expectation spelled out.
    last = members[-1]["case"]
    path = os.path.join(out, last, "results.json")
    with open(path) as f:
        res = json.load(f)
    res["expectations"][0]["pass"] = False
    res["verdict"] = "fail"
    with open(path, "w") as f:
        json.dump(res, f)
    subprocess.run(["/usr/bin/python3", REPORT, "--index", out], check=True)
    header, rows = index_rows(out)
    with open(os.path.join(out, "index.md")) as f:
        md = f.read()
    check(rows[0][0] == last and rows[0][1] == "fail"
          and f"**{last}** fails: {res['expectations'][0]['what']}" in md,
          f"dashboard: the failing case first with its failing expectation ({rows[0][:2]})")
    res["expectations"][0]["pass"] = True
    res["verdict"] = "pass"
    with open(path, "w") as f:
        json.dump(res, f)


def check_baseline(verify, baseline, out):
    """verify --baseline: the same sweep has no regression; against a baseline whose run had
    half the L1(rho), that run is one, in the log, the report and, asked, the exit status."""
    args = [verify, "--case", "noh-1d", "--quick", "--jobs", "2", "--out", out, "--baseline",
            baseline]
    p = subprocess.run(args, env=ENV, capture_output=True, text=True)
    with open(os.path.join(out, "noh-1d", "report.md")) as f:
        md = f.read()
    check(p.returncode == 0 and "## Against the baseline" in md and "; 0 regressions" in md,
          f"baseline: the same sweep, 0 regressions ({p.returncode})")
    path = os.path.join(baseline, "noh-1d", "results.json")
    with open(path) as f:
        res = json.load(f)
    run = res["runs"][0]
    run["errors"]["rho"]["L1"] /= 2
    with open(path, "w") as f:
        json.dump(res, f)
    p = subprocess.run(args + ["--fail-on-regression"], env=ENV, capture_output=True, text=True)
    with open(os.path.join(out, "noh-1d", "report.md")) as f:
        md = f.read()
    flagged = [line for line in p.stderr.splitlines() if "REGRESSION" in line]
    check(p.returncode == 1 and len(flagged) == 1 and "L1(rho)" in flagged[0],
          f"baseline: a run twice as bad fails with --fail-on-regression ({p.returncode}, {flagged})")
    check("; 1 regressions" in md and flagged[0].split("REGRESSION ")[1] in md,
          "baseline: the report lists the regression")


def live_progress(verify, case, out):
    """verify's stderr as a terminal sees it."""
    pid, fd = pty.fork()
    if pid == 0:
        os.execve(verify, [verify, "--case", case, "--quick", "--no-report", "--fresh",
                           "--jobs", "1", "--out", out], ENV)
    text = b""
    while True:
        try:
            chunk = os.read(fd, 4096)
        except OSError:  # the child closed the terminal
            break
        if not chunk:
            break
        text += chunk
    _, status = os.waitpid(pid, 0)
    return os.waitstatus_to_exitcode(status), text.decode(errors="replace")


def main():
    verify = os.path.abspath(sys.argv[1])
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        p = subprocess.run([verify, "--case", "noh", "--quick", "--fresh", "--jobs", "2",
                            "--out", out], env=ENV, capture_output=True, text=True)
        check(p.returncode == 0, f"verify --case noh --quick exits 0 ({p.returncode})")
        names = sorted(d for d in os.listdir(out) if d.startswith("noh-"))
        cases = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases")
        family = sorted(f[:-len(".toml")] for f in os.listdir(cases)
                        if f.startswith("noh-") and f.endswith(".toml"))
        check(len(family) >= 2 and names == family,
              f"the family's members ran ({names}, cases/ has {family})")
        members = []
        for name in names:
            folder = os.path.join(out, name)
            check(f"report: {folder}/report.html and {folder}/report.md" in p.stderr,
                  f"{name}: verify names its report")
            members.append(check_member(folder))
        check(f"family report: {out}/noh/report.html" in p.stderr, "verify names the family page")
        check_family(os.path.join(out, "noh"), members)

        check_index(out, members)
        check_large_sweep(verify, os.path.join(tmp, "large"))
        check_baseline(verify, out, os.path.join(tmp, "again"))

        code, text = live_progress(verify, "noh-1d", os.path.join(tmp, "live"))
        with open(os.path.join(tmp, "live", "noh-1d", "results.json")) as f:
            total = len(json.load(f)["runs"])
        bars = re.findall(r"\r\[([#.]{30})\] (\d+)/(\d+)  not ok (\d+)  ETA (\d+):(\d\d)", text)
        check(code == 0, f"verify in a terminal exits 0 ({code})")
        check(len(bars) == total and all(int(b[2]) == total for b in bars),
              f"one bar per finished run of {total} ({len(bars)})")
        check([int(b[1]) for b in bars] == list(range(1, total + 1)), "the bar counts up to N/N")
        check(bars and bars[-1][0] == "#" * 30 and bars[-1][4:] == ("0", "00"),
              "the last bar is full with ETA 0:00")
        check(all(int(b[5]) < 60 for b in bars), "ETA seconds below 60")
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)


if __name__ == "__main__":
    main()
