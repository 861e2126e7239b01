"""Checks that Plugin/paraviz/md.py and the readers' C++ element table agree.

Run: check_element_radii.py PRINT_ELEMENT_RADII MD_PY
PRINT_ELEMENT_RADII is the program Testing/Data/PrintElementRadii.cxx (it prints the table of
src/io/Elements.cxx); MD_PY is Plugin/paraviz/md.py, loaded by path (no ParaView needed). The
symbols (ELEMENTS, in order of atomic number), the radii (ELEMENT_RADII) and DEFAULT_RADIUS must
be the same. Prints "element radii: passed" when they are.
"""
import importlib.util
import subprocess
import sys

program, md_path = sys.argv[1], sys.argv[2]
spec = importlib.util.spec_from_file_location("paraviz_md", md_path)
md = importlib.util.module_from_spec(spec)
spec.loader.exec_module(md)

table = {}
symbols = []
default = None
printed = subprocess.run([program], check=True, capture_output=True, text=True).stdout
for line in printed.split("\n"):
    words = line.split()
    if len(words) == 2 and words[0] == "default":
        default = float(words[1])
    elif len(words) == 3:
        symbols.append(words[1])
        table[words[1]] = float(words[2])

failures = []
if symbols != list(md.ELEMENTS):
    failures.append("md.ELEMENTS differs from the C++ symbols")
for symbol in sorted(set(table) | set(md.ELEMENT_RADII)):
    cxx, py = table.get(symbol), md.ELEMENT_RADII.get(symbol)
    if cxx is None or py is None or abs(cxx - py) > 1e-9:
        failures.append("%s: C++ %s, md.py %s" % (symbol, cxx, py))
if default is None or abs(default - md.DEFAULT_RADIUS) > 1e-9:
    failures.append("default radius: C++ %s, md.py %s" % (default, md.DEFAULT_RADIUS))
for f in failures:
    print("FAIL:", f)
print("element radii (%d elements): %s" % (len(table), "FAILED" if failures else "passed"))
sys.exit(1 if failures else 0)
