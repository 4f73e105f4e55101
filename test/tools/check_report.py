#!/usr/bin/python3
"""check_report.py REPORT.md: passes when every claim under "must hold" in a reproduction's
report holds (the paper's own claims are reported, holds or not, and not checked here)."""
import sys

text = open(sys.argv[1]).read()
section = text.split("These follow from the mechanism and must hold:")[1].split("These are the paper's claims")[0]
claims = [line for line in section.splitlines() if line.startswith("- ")]
failed = [c for c in claims if "**holds**" not in c]
print(f"{len(claims) - len(failed)} of {len(claims)} must-hold claims hold")
for c in failed:
    print("FAILED:", c)
sys.exit(1 if failed or len(claims) < 5 else 0)
