"""Counts test cases in catkin's JUnit XML results: prints "PASSED FAILED".

rostest writes a wrapper file beside rosunit's own; only the innermost files are counted so that
no test counts twice.
"""
import os
import sys
import xml.etree.ElementTree as ET


def main(folder):
    passed = failed = 0
    for dirpath, _, files in os.walk(folder):
        for name in sorted(files):
            if not name.endswith(".xml") or name.startswith("rostest-"):
                continue
            try:
                tree = ET.parse(os.path.join(dirpath, name))
            except ET.ParseError:
                failed += 1
                continue
            for case in tree.iter("testcase"):
                bad = case.find("failure") is not None or case.find("error") is not None
                skipped = case.find("skipped") is not None or case.get("status") == "notrun"
                if bad:
                    failed += 1
                elif not skipped:
                    passed += 1
    print(passed, failed)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/test_results")
