#!/usr/bin/env python3
"""Each runtime library needs only what the libraries it links define: every
facet symbol an archive leaves undefined is defined by the archive itself or
by one it links, directly or through them (runtime/CMakeLists.txt's USES). A
call into a folder above, declared by hand past the include check, fails here.

    check_link_closure.py NM NAME=ARCHIVE[:USED,USED...] ...

NAME is a library (core, scene, ...), ARCHIVE its file, USED the names of the
libraries it links directly.
"""

import subprocess
import sys


def symbols(nm, archive, which):
    """Demangled names of the archive's defined or undefined symbols."""
    output = subprocess.run([nm, "-C", "--" + which + "-only", archive], capture_output=True, text=True,
                            check=True).stdout
    names = set()
    for line in output.splitlines():
        parts = line.split(None, 2 if which == "defined" else 1)
        if which == "defined" and len(parts) == 3:
            names.add(parts[2])
        elif which == "undefined" and len(parts) == 2:
            names.add(parts[1])
    return names


def main():
    nm = sys.argv[1]
    archives, uses = {}, {}
    for argument in sys.argv[2:]:
        name, rest = argument.split("=", 1)
        archive, _, used = rest.partition(":")
        archives[name] = archive
        uses[name] = [u for u in used.split(",") if u]

    def closure(name):
        seen, todo = set(), [name]
        while todo:
            current = todo.pop()
            if current not in seen:
                seen.add(current)
                todo.extend(uses.get(current, []))
        return seen

    defined = {name: symbols(nm, archive, "defined") for name, archive in archives.items()}
    failures = 0
    for name in sorted(archives):
        reachable = closure(name)
        available = set().union(*(defined[n] for n in reachable if n in defined))
        missing = sorted(s for s in symbols(nm, archives[name], "undefined") if "facet::" in s and s not in available)
        if missing:
            failures += 1
            owners = sorted(n for n in defined if n not in reachable and defined[n] & set(missing))
            print("FAIL: facet_%s needs %d facet symbol(s) that the libraries it links (%s) do not define%s:"
                  % (name, len(missing), ", ".join(sorted(reachable)),
                     " (defined in " + ", ".join(owners) + ")" if owners else ""))
            for symbol in missing[:10]:
                print("    " + symbol)
        else:
            print("ok: facet_%s needs only %s" % (name, ", ".join(sorted(reachable))))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
