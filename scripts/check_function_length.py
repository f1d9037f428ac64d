#!/usr/bin/env python3
"""Fails when a function of the project's C++ is longer than the limit (120
lines by default, main 80): issue 25's rule, so that a long function becomes
a few named steps before it lands. Counts a function's lines from the line
that opens its body to the line that closes it; lambdas count in the function
that holds them.
    scripts/check_function_length.py [LIMIT]
"""
import re
import subprocess
import sys
from pathlib import Path

root = Path(__file__).resolve().parent.parent
limit = int(sys.argv[1]) if len(sys.argv) > 1 else 120
main_limit = 80
control = re.compile(r"^\s*(\}\s*)?(if|for|while|switch|else|do|catch|try)\b|\b(if|for|while|switch)\s*\(")
opens_function = re.compile(r"\)\s*(const)?\s*(noexcept)?\s*(override)?\s*(->\s*[\w:<>, ]+)?\s*\{")


def code_of(line):
    """the line without comments, strings and character literals"""
    line = re.sub(r"//.*", "", line)
    line = re.sub(r'"([^"\\]|\\.)*"', '""', line)
    return re.sub(r"'([^'\\]|\\.)'", "''", line)


def long_functions(path):
    stack, found = [], []
    for i, line in enumerate(path.read_text(errors="replace").split("\n")):
        code = code_of(line)
        for ch in code:
            if ch == "{":
                stack.append((i, bool(opens_function.search(code)) and not control.search(code), code.strip()))
            elif ch == "}" and stack:
                start, is_function, head = stack.pop()
                n = i - start + 1
                cap = main_limit if re.match(r"int main\s*\(", head) else limit
                if is_function and n > cap:
                    found.append((n, cap, start + 1, head[:100]))
    return found


files = subprocess.run(["git", "ls-files", "*.cpp", "*.h"], capture_output=True, text=True, cwd=root, check=True).stdout.split()
bad = [(path, *f) for path in files for f in long_functions(root / path)]
for path, n, cap, line, head in sorted(bad, key=lambda b: -b[1]):
    print(f"{path}:{line}: {n} lines (limit {cap}): {head}")
if bad:
    sys.exit(f"check_function_length: {len(bad)} function(s) over the limit; split them into named steps")
print(f"check_function_length: every function of {len(files)} files within {limit} lines (main {main_limit})")
