"""``make fuzz``: many fuzz cases (default 10 000), counted by kind; writes docs/fuzz.md.

Usage: ``python -m tests.fuzz.profile [N] [--write docs/fuzz.md] [--skip-new-options]``.
Cases are ``random.Random(i)`` for ``i < N`` (reproducible); each failure is printed, and a
progress line every 500 cases.  ``--skip-new-options`` leaves out the options added for issue 19
(to count the code before it).  Ctrl-C (SIGINT) ends the run after the current case and writes
the counts so far, marked as interrupted (a long profile on a shared machine keeps its result).
"""

from __future__ import annotations

import collections
import datetime as dt
import random
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from tests.fuzz.cases import Case, any_case, check, run_case


def main(argv: list[str]) -> int:
    n = int(next((a for a in argv if a.isdigit()), "10000"))
    write = argv[argv.index("--write") + 1] if "--write" in argv else None
    skip_new = "--skip-new-options" in argv
    total: collections.Counter[str] = collections.Counter()
    failed: collections.Counter[str] = collections.Counter()
    reasons: collections.Counter[str] = collections.Counter()
    with tempfile.TemporaryDirectory() as tmp:  # warm up: imports are not a case's time
        run_case(Case("warm-up", ["list"]), Path(tmp))
    t0 = time.time()
    examples = []
    stop: list[int] = []
    old = signal.signal(signal.SIGINT, lambda signum, frame: stop.append(signum))
    done = 0
    for i in range(n):
        if stop:
            break
        if i and i % 500 == 0:
            print(f"{i} cases, {sum(failed.values())} failed, {time.time() - t0:.0f} s", flush=True)
        done = i + 1
        case = any_case(random.Random(i))
        if skip_new and case.new_option:
            continue
        kind = case.kind.split("[")[0]
        total[kind] += 1
        why = check(case)
        if why:
            failed[kind] += 1
            reasons[why.split(":")[0]] += 1
            if len(examples) < 20:
                examples.append(f"{i}: {case.describe()}: {why}")
            print(f"{i}: {case.describe()}: {why}", flush=True)
    signal.signal(signal.SIGINT, old)
    elapsed = time.time() - t0
    n_run, n_fail = sum(total.values()), sum(failed.values())
    cut = f" (interrupted after case {done - 1} of {n})" if stop else ""
    print(f"{n_fail} of {n_run} cases failed ({elapsed:.0f} s){cut}")
    if write:
        commit = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, check=False
        ).stdout.strip()
        rows = "\n".join(f"| {k} | {total[k]} | {failed[k]} |" for k in sorted(total))
        text = f"""# Fuzz suite: last result of `make fuzz`

Bad-input contract (issue 19): every mutated scenario, preset or kinematics file and every CLI
call with a mutated option or output path ends with exit code 2, one line on stderr, no traceback,
the offending key or option named, nothing written.  Cases: `tests/fuzz/cases.py`; `make test`
runs 320 of them through hypothesis (derandomised), `make fuzz` runs
`python -m tests.fuzz.profile 10000 --write docs/fuzz.md`.

Last run: {dt.date.today().isoformat()}, commit {commit}, {n_run} cases in {elapsed:.0f} s{cut}:
**{n_fail} failed**.

| kind | cases | failed |
|---|---|---|
{rows}
"""
        if examples:
            text += "\nFirst failures:\n\n" + "\n".join(f"- `{e}`" for e in examples) + "\n"
        Path(write).write_text(text)
    return 1 if n_fail else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
