#!/usr/bin/env python3
"""Every C++ source of the repository is formatted by .clang-format (clang-format from Debian, script/bootstrap).
Usage: check_format.py CLANG_FORMAT ROOT"""
import os
import subprocess
import sys

clang_format, root = sys.argv[1], sys.argv[2]
try:
    listed = subprocess.run(["git", "-C", root, "ls-files", "*.cpp", "*.hpp", "*.cpp.in"], check=True, capture_output=True, text=True).stdout.split()
except (subprocess.CalledProcessError, FileNotFoundError):
    listed = [os.path.relpath(os.path.join(d, f), root) for d, _, fs in os.walk(root) if "/build" not in d and "/." not in d
              for f in fs if f.endswith((".cpp", ".hpp"))]
files = [f for f in listed if os.path.isfile(os.path.join(root, f))]
bad = []
for i in range(0, len(files), 50):
    chunk = files[i:i + 50]
    r = subprocess.run([clang_format, "--dry-run", "-Werror", "--style=file", *chunk], cwd=root, capture_output=True, text=True)
    if r.returncode != 0:
        bad += sorted({line.split(":")[0] for line in r.stderr.splitlines() if ": error:" in line})
for f in bad:
    print(f"not clang-formatted: {f} (run: clang-format -i {f})", file=sys.stderr)
print(f"{len(files)} files checked, {len(bad)} not formatted")
sys.exit(1 if bad else 0)
