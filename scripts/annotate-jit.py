#!/usr/bin/env python3
"""Where inside a JIT-compiled method the time goes, instruction by instruction.

HotSpot prints a compiled method's machine code with
  -XX:+UnlockDiagnosticVMOptions -XX:CompileCommand=print,CLASS::METHOD
but, without a working hsdis library, only as hex (Debian's libhsdis0-fcml lacks the
decode_instructions_virtual entry JDK 17 asks for). This script decodes the last C2 compile
of METHOD in that output with objdump, and, given perf's samples of the same run, writes how
many samples fell on each instruction:

  perf record -e cpu-clock -F 2000 -o perf.data -- java ... -XX:CompileCommand=print,... > asm.txt
  perf script -i perf.data -F ip | sort | uniq -c > ips.txt
  scripts/annotate-jit.py asm.txt VectorWalk::walk4 ips.txt > walk4.annotated
  sort -rn walk4.annotated | head -40

A sample usually lands on the instruction after the one that waited (skid): after a load
that missed, or after a branch that was mispredicted.
"""
import re
import subprocess
import sys
import tempfile


def last_c2_compile(lines, method):
    start = None
    for i, line in enumerate(lines):
        if line.startswith("Compiled method (c2)") and method in line and " % " not in line:
            start = i
    if start is None:
        sys.exit(f"no C2 compile of {method} in the output")
    return start


def machine_code(lines, start):
    """The bytes of the [MachCode] section after line start, its first address, and the
    source lines HotSpot noted for addresses."""
    code, base, notes, inside = bytearray(), None, {}, False
    for line in lines[start:]:
        if line.startswith("[MachCode]"):
            inside = True
        elif line.startswith("[/MachCode]"):
            break
        elif inside:
            m = re.match(r"\s+0x([0-9a-f]+): ((?:[0-9a-f]{2,8}\s?\|?\s?)+)$", line)
            if m:
                address = int(m.group(1), 16)
                if base is None:
                    base = address
                data = bytes.fromhex(re.sub(r"[\s|]", "", m.group(2)))
                offset = address - base
                if offset > len(code):
                    code += b"\x90" * (offset - len(code))
                code[offset:offset + len(data)] = data
            elif base is not None and "; - " in line:
                notes.setdefault(base + len(code), []).append(line.split("; - ", 1)[1].strip())
    if base is None:
        sys.exit("no machine code after the compile's header")
    return bytes(code), base, notes


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit("usage: annotate-jit.py PRINT_ASSEMBLY_OUTPUT CLASS::METHOD [PERF_IPS]")
    lines = open(sys.argv[1], errors="replace").read().split("\n")
    code, base, notes = machine_code(lines, last_c2_compile(lines, sys.argv[2]))
    samples = {}
    if len(sys.argv) == 4:
        for line in open(sys.argv[3]):
            count, ip = line.split()
            samples[int(ip, 16)] = int(count)
    with tempfile.NamedTemporaryFile(suffix=".bin") as f:
        f.write(code)
        f.flush()
        listing = subprocess.run(["objdump", "-D", "-b", "binary", "-mi386:x86-64", "-M", "intel",
                                  f"--adjust-vma={base:#x}", f.name], capture_output=True, text=True,
                                 check=True).stdout
    inside = sum(c for a, c in samples.items() if base <= a < base + len(code))
    print(f"# {sys.argv[2]}: {len(code)} bytes at {base:#x}, {inside} of {sum(samples.values())} samples")
    for line in listing.split("\n"):
        m = re.match(r"\s*([0-9a-f]+):", line)
        if not m:
            continue
        address = int(m.group(1), 16)
        for note in notes.get(address, []):
            print(f"      ; {note}")
        count = samples.get(address, 0)
        print(f"{count:5d} {line}" if count else f"      {line}")


if __name__ == "__main__":
    main()
