#!/usr/bin/python3
"""Every ctest name is short, printable ASCII, without '#' or a parameter dump
("264-byte object <...>": GoogleTest prints a parameter it has no PrintTo for as its
bytes, which differ between builds).

usage: check_test_names.py CTEST BUILD_DIR"""
import re
import subprocess
import sys


def main():
    ctest, build = sys.argv[1:3]
    out = subprocess.run([ctest, "-N", "--test-dir", build], capture_output=True, text=True, check=True).stdout
    names = re.findall(r"^\s*Test\s+#\d+: (.*)$", out, re.M)
    bad = [n for n in names if len(n) > 200 or "#" in n or "byte object" in n or "GetParam" in n
           or not all(32 < ord(c) < 127 for c in n)]
    for n in bad:
        print("bad test name:", n[:200])
    print(f"{len(names)} test names, {len(bad)} bad")
    return 1 if bad or not names else 0


if __name__ == "__main__":
    sys.exit(main())
