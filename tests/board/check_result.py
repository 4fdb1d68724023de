#!/usr/bin/env python3
"""The host side of one guest test: reads its result from the GoogleTest XML the
emulated board wrote (tests/board/board_tests.cmake.in registers one call per test).
Usage: check_result.py RESULTS.xml Suite.Test
Exits 0 when the test passed in the guest, 77 (ctest's skip) when it skipped
there, and 1 with the guest's failure messages when it failed or did not run."""
import os
import sys
import xml.etree.ElementTree as ElementTree

SKIPPED = 77


def fail(message):
    print(message)
    return 1


def main(xml_path, full_name):
    suite, _, name = full_name.partition(".")
    folder = os.path.dirname(xml_path)
    if not os.path.exists(xml_path):
        return fail(f"{full_name}: the guest wrote no {os.path.basename(xml_path)} "
                    f"(console: {folder}/console.log, kernel log: {folder}/dmesg.txt)")
    cases = ElementTree.parse(xml_path).getroot().iter("testcase")
    case = next((c for c in cases if c.get("classname") == suite and c.get("name") == name), None)
    if case is None:
        return fail(f"{full_name}: not in {xml_path}; the guest did not run it "
                    f"(console: {folder}/console.log)")
    failures = case.findall("failure")
    if failures:
        for failure in failures:
            print(failure.text or failure.get("message", ""))
        log = os.path.splitext(xml_path)[0] + ".log"
        return fail(f"{full_name} failed in the guest (its output: {log})")
    skipped = case.find("skipped")
    if skipped is not None or case.get("result") == "skipped":
        message = skipped.get("message", "") if skipped is not None else ""
        print(f"{full_name} skipped in the guest: {message}")
        return SKIPPED
    print(f"{full_name} passed in the guest ({case.get('time')} s)")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: check_result.py RESULTS.xml Suite.Test")
    sys.exit(main(sys.argv[1], sys.argv[2]))
