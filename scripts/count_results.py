#!/usr/bin/python3
"""Counts test cases in JUnit XML results plus extra check statuses; prints 'N passed, N failed'."""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def main():
    results_dir, extra_dir, build_rc = sys.argv[1], sys.argv[2], int(sys.argv[3])
    passed = failed = skipped = 0
    failures = []
    for path in sorted(glob.glob(os.path.join(results_dir, "**", "*.xml"), recursive=True)):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError:
            failed += 1
            failures.append(os.path.basename(path) + " (unreadable result)")
            continue
        cases = list(root.iter("testcase"))
        if not cases:
            # A rostest whose test node never reported leaves a suite with an error but no case.
            if int(root.get("errors", "0")) or int(root.get("failures", "0")):
                failed += 1
                failures.append(os.path.basename(path))
            continue
        for case in cases:
            name = "%s.%s" % (case.get("classname"), case.get("name"))
            problem = case.find("failure")
            if problem is None:
                problem = case.find("error")
            if problem is not None:
                failed += 1
                # The message says why; CI shows only this summary and the log's tail.
                text = (problem.get("message") or problem.text or "").strip().splitlines()
                failures.append(name + "".join("\n    " + t for t in text[:12]))
            elif case.find("skipped") is not None or case.get("status") == "notrun":
                skipped += 1
            else:
                passed += 1
    for path in sorted(glob.glob(os.path.join(extra_dir, "*.status"))):
        with open(path) as f:
            if f.read().strip() == "pass":
                passed += 1
            else:
                failed += 1
                failures.append("check " + os.path.basename(path)[:-7])
    if build_rc != 0:
        failed += 1
        failures.append("catkin_make run_tests exited %d (a test binary did not build or run)" % build_rc)
    for name in failures:
        print("FAILED: " + name)
    line = "%d passed, %d failed" % (passed, failed)
    if skipped:
        line += ", %d skipped" % skipped
    print(line)
    sys.exit(0 if failed == 0 and passed > 0 else 1)


if __name__ == "__main__":
    main()
