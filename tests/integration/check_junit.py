#!/usr/bin/python3
"""Checks that a file is a JUnit XML report as CI servers read it (Jenkins' and GitLab's
schema: testsuites > testsuite > testcase, counts that add up, a failure element with a
message), with Python's XML parser. Usage: check_junit.py FILE EXPECTED_FAILURES.
Prints the failures' messages; exit 0 when well-formed and the counts match."""
import sys
import xml.etree.ElementTree as ET

root = ET.parse(sys.argv[1]).getroot()
assert root.tag == "testsuites", root.tag
suites = root.findall("testsuite")
assert len(suites) == 1, len(suites)
suite = suites[0]
cases = suite.findall("testcase")
failed = [c for c in cases if c.find("failure") is not None]
assert int(suite.get("tests")) == len(cases) == int(root.get("tests")) > 0
assert int(suite.get("failures")) == len(failed) == int(root.get("failures"))
float(suite.get("time"))
for c in cases:
    assert c.get("name") and c.get("classname", "").startswith("flowlens.regress."), c.attrib
for c in failed:
    print(c.get("classname"), c.get("name"), "|", c.find("failure").get("message"))
sys.exit(0 if len(failed) == int(sys.argv[2]) else f"{len(failed)} failures, not {sys.argv[2]}")
