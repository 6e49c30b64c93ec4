#!/usr/bin/env python3
"""Counts the JUnit results of a test run and prints one line: N passed, N failed[, N skipped].

Exits non-zero on any failure or when no test ran. Failed cases are listed before the line, each with its
result file and the first lines of its failure message: CI shows only the end of the output, and a failure
that cannot be read there (which scenario, what it saw) cannot be fixed.
"""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

MESSAGE_LINES = 12


def count(results_dir, extra):
    passed, failed, skipped, names = 0, 0, 0, []
    for path in sorted(Path(results_dir).rglob("*.xml")):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as error:
            failed += 1
            names.append(f"{path.name}: unreadable result ({error})")
            continue
        for case in root.iter("testcase"):
            name = f"{case.get('classname', '')}.{case.get('name', '')}"
            problem = case.find("failure")
            if problem is None:
                problem = case.find("error")
            if problem is not None:
                failed += 1
                text = (problem.get("message") or "") + "\n" + (problem.text or "")
                lines = [line for line in text.splitlines() if line.strip()][:MESSAGE_LINES]
                names.append("\n    ".join([f"{name} ({path.name})"] + [line[:300] for line in lines]))
            elif case.find("skipped") is not None or case.get("status") == "notrun":
                skipped += 1
            else:
                passed += 1
    for item in extra:  # "name=pass|fail" for checks run outside catkin (lint)
        name, _, outcome = item.partition("=")
        if outcome == "pass":
            passed += 1
        else:
            failed += 1
            names.append(name)
    return passed, failed, skipped, names


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: test_summary.py RESULTS_DIR [name=pass|fail ...]")
    passed, failed, skipped, names = count(sys.argv[1], sys.argv[2:])
    for name in names:
        print(f"FAILED: {name}")
    line = f"{passed} passed, {failed} failed"
    if skipped:
        line += f", {skipped} skipped"
    print(line)
    sys.exit(1 if failed or passed == 0 else 0)


if __name__ == "__main__":
    main()
