#!/usr/bin/env python3
"""Where the bytes of a .wasm go: section sizes, and (when the module has a "name" section,
e.g. linked with --profiling-funcs) code size grouped by C++ namespace / library.
Usage: wasm/bench/wasm_size_report.py build.wasm [--top N]"""
import re
import subprocess
import sys
from collections import defaultdict


def leb(b, i):
    r = s = 0
    while True:
        x = b[i]
        i += 1
        r |= (x & 0x7F) << s
        s += 7
        if x < 0x80:
            return r, i


def sections(b):
    i = 8
    while i < len(b):
        sid = b[i]
        size, j = leb(b, i + 1)
        yield sid, j, size
        i = j + size


def main():
    path = sys.argv[1]
    top = int(sys.argv[sys.argv.index("--top") + 1]) if "--top" in sys.argv else 15
    b = open(path, "rb").read()
    names = {0: "custom", 1: "type", 2: "import", 3: "function", 4: "table", 5: "memory", 6: "global",
             7: "export", 8: "start", 9: "element", 10: "code", 11: "data", 12: "datacount", 13: "tag"}
    n_imports = 0
    bodies = []
    fnames = {}
    print(f"{path}: {len(b)} bytes")
    for sid, off, size in sections(b):
        label = names.get(sid, str(sid))
        if sid == 0:
            nlen, j = leb(b, off)
            label += ":" + b[j:j + nlen].decode()
            if b[j:j + nlen] == b"name":
                k = j + nlen
                while k < off + size:
                    sub, k = leb(b, k)
                    sl, k = leb(b, k)
                    if sub == 1:
                        cnt, m = leb(b, k)
                        for _ in range(cnt):
                            idx, m = leb(b, m)
                            ln, m = leb(b, m)
                            fnames[idx] = b[m:m + ln].decode(errors="replace")
                            m += ln
                    k += sl
        print(f"  section {label:<20} {size:>9} bytes")
        if sid == 2:
            cnt, j = leb(b, off)
            for _ in range(cnt):
                for _ in range(2):
                    ln, j = leb(b, j)
                    j += ln
                kind = b[j]
                j += 1
                if kind == 0:
                    _, j = leb(b, j)
                    n_imports += 1
                elif kind == 1:
                    j += 1
                    flags, j = leb(b, j)
                    _, j = leb(b, j)
                    if flags & 1:
                        _, j = leb(b, j)
                elif kind == 2:
                    flags, j = leb(b, j)
                    _, j = leb(b, j)
                    if flags & 1:
                        _, j = leb(b, j)
                elif kind == 3:
                    j += 1
                    if b[j - 1] == 0:  # mutability byte follows the type
                        pass
                    j += 1
                elif kind == 4:
                    j += 1
                    _, j = leb(b, j)
        if sid == 10:
            cnt, j = leb(b, off)
            for _ in range(cnt):
                sz, k = leb(b, j)
                bodies.append(sz + (k - j))
                j = k + sz
    if not fnames:
        print("  (no name section: link with --profiling-funcs for a per-library breakdown)")
        return
    raw = [fnames.get(n_imports + i, f"f{i}") for i in range(len(bodies))]
    try:
        dem = subprocess.run(["c++filt"], input="\n".join(raw), capture_output=True, text=True).stdout.split("\n")
    except OSError:
        dem = raw
    groups = defaultdict(int)
    per_fn = []
    for name, size in zip(dem, bodies):
        if "nlohmann" in name:
            g = "nlohmann-json"
        elif "Eigen" in name:
            g = "Eigen"
        elif "emscripten" in name or "embind" in name.lower() or name.startswith("_embind"):
            g = "embind"
        elif "gancnmp::wasm" in name:
            g = "wasm adapters"
        elif "gancnmp" in name:
            g = "gancnmp core"
        elif re.search(r"std::|__cxa|__cxx|libcpp|__1::|operator new|operator delete", name):
            g = "libc++/libc++abi"
        else:
            g = "libc / other"
        groups[g] += size
        per_fn.append((size, name))
    total = sum(bodies)
    print(f"  code by library (attributed by function name; inlined code counts for its caller):")
    for g, s in sorted(groups.items(), key=lambda x: -x[1]):
        print(f"    {g:<20} {s:>9} bytes  {100 * s / total:5.1f}%")
    print(f"  largest functions:")
    for s, n in sorted(per_fn, reverse=True)[:top]:
        print(f"    {s:>8}  {n[:110]}")


if __name__ == "__main__":
    main()
