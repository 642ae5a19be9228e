#!/usr/bin/env python3
"""The grading checks: an exercise's checks and golden, run on a known answer, fail exactly
where they should (exercises/grading/README.md).

  expect.py checks BINARY [FAILING]      run an exercise's checks linked with a known answer;
                                         the checks that fail must be exactly FAILING (comma-
                                         separated names, empty: every check passes)
  expect.py golden pass|fail RENDER BROUGHAM SCENE GOLDEN OUT [COMPARE...]
                                         draw SCENE with the answer, compare it with GOLDEN;
                                         the comparison must pass, or must fail
Exit 0 when the outcome is the expected one, 1 otherwise, saying what differed.
"""
import json
import os
import subprocess
import sys
import tempfile


def checks(binary, expected):
    expected = set(filter(None, expected.split(',')))
    with tempfile.TemporaryDirectory() as tmp:
        report = os.path.join(tmp, 'report.json')
        subprocess.run([binary, f'--gtest_output=json:{report}'], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, check=False)
        with open(report, encoding='utf-8') as f:
            suites = json.load(f)['testsuites']
    ran = {t['name']: bool(t.get('failures')) for s in suites for t in s['testsuite']}
    failed = {name for name, failing in ran.items() if failing}
    unknown = expected - set(ran)
    if unknown:
        print(f'{binary}: no checks named {", ".join(sorted(unknown))}')
        return 1
    if failed == expected:
        print(f'{binary}: {len(failed)} of {len(ran)} checks fail, as expected: '
              f'{", ".join(sorted(failed)) or "none"}')
        return 0
    for name in sorted(expected - failed):
        print(f'{binary}: {name} passes; it should fail on this answer')
    for name in sorted(failed - expected):
        print(f'{binary}: {name} fails; it should pass on this answer')
    return 1


def golden(expect, render, brougham, scene, golden_png, out, compare):
    drawn = subprocess.run([render, scene, out], capture_output=True, text=True)
    if drawn.returncode != 0:
        outcome, why = 'fail', drawn.stderr.strip()
    else:
        compared = subprocess.run([brougham, 'compare', out, golden_png, *compare],
                                  capture_output=True, text=True)
        outcome = 'pass' if compared.returncode == 0 else 'fail'
        why = next((line for line in compared.stdout.splitlines() if 'verdict' in line),
                   f'compare exited {compared.returncode}')
    word = 'passes' if outcome == 'pass' else 'fails'
    print(f'{render} on {scene}: the golden comparison {word} ({why.strip()})')
    return 0 if outcome == expect else 1


def main(argv):
    if len(argv) >= 2 and argv[1] == 'checks':
        return checks(argv[2], argv[3] if len(argv) > 3 else '')
    if len(argv) >= 8 and argv[1] == 'golden' and argv[2] in ('pass', 'fail'):
        return golden(argv[2], *argv[3:8], argv[8:])
    print(__doc__)
    return 64


if __name__ == '__main__':
    sys.exit(main(sys.argv))
