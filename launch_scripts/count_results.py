"""Counts test cases in catkin's JUnit XML results: prints "PASSED FAILED".

rostest writes a wrapper file beside rosunit's own; only the innermost files are counted so that
no test counts twice. With --failures it prints, instead, each failed case with the first lines of
its message, so that a CI log names the assertion that failed.
"""
import os
import sys
import xml.etree.ElementTree as ET

MESSAGE_LINES = 25


def result_files(folder):
    for dirpath, _, files in os.walk(folder):
        for name in sorted(files):
            if name.endswith(".xml") and not name.startswith("rostest-"):
                yield os.path.join(dirpath, name)


def main(argv):
    failures = "--failures" in argv
    args = [a for a in argv if a != "--failures"]
    folder = args[0] if args else "build/test_results"
    passed = failed = 0
    for path in result_files(folder):
        try:
            tree = ET.parse(path)
        except ET.ParseError as e:
            failed += 1
            if failures:
                print("%s: unreadable result file (%s)" % (path, e))
            continue
        for case in tree.iter("testcase"):
            bad = case.find("failure")
            if bad is None:
                bad = case.find("error")
            skipped = case.find("skipped") is not None or case.get("status") == "notrun"
            if bad is not None:
                failed += 1
                if failures:
                    text = (bad.get("message") or "") + "\n" + (bad.text or "")
                    lines = [l for l in text.splitlines() if l.strip()][:MESSAGE_LINES]
                    print("FAILED %s: %s.%s" % (os.path.relpath(path, folder),
                                                case.get("classname"), case.get("name")))
                    for line in lines:
                        print("    " + line)
            elif not skipped:
                passed += 1
    if not failures:
        print(passed, failed)


if __name__ == "__main__":
    main(sys.argv[1:])
