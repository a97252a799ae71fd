#!/bin/sh
# The layers of sid (docs/design.md, "The house"): every project include of every part must come from a part
# it may use, and MPI / HDF5 only appear in the seams. Prints each violation as file:line and fails on any.
root="$1"
cd "$root" || exit 2
status=0

# check DIR ALLOWED_PREFIXES...: every `#include "x/..."` in DIR names one of the allowed parts.
check() {
  dir="$1"
  shift
  allowed="$*"
  for f in $(find "$dir" -name '*.h' -o -name '*.cpp' | sort); do
    grep -n '^#include "' "$f" | while IFS= read -r line; do
      inc=$(echo "$line" | sed 's/.*#include "\([^"]*\)".*/\1/')
      part=${inc%%/*}
      [ "$part" = "$inc" ] && continue  # a file of the same folder
      ok=0
      for a in $allowed; do
        case "$inc" in "$a"/* | "$a") ok=1 ;; esac
      done
      if [ $ok = 0 ]; then
        echo "$f:${line%%:*}: $dir may not include \"$inc\" (allowed: $allowed)"
        echo x >> "$tmp"
      fi
    done
  done
}
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
check src/core core
check src/theory theory
check src/campaign campaign
check src/analysis core analysis
check src/physics core physics neighbor
check src/neighbor core physics neighbor
# The engine sees the decomposition only through its abstract interface.
check src/engine core physics neighbor theory engine decomposition/domain_exchange.h decomposition/communicator.h
check src/sensors core physics neighbor engine analysis theory sensors decomposition/communicator.h
check src/channel core physics neighbor engine analysis theory sensors channel decomposition/communicator.h
check decomposition core physics neighbor engine analysis decomposition
check io core physics neighbor engine analysis theory sensors channel decomposition campaign io
[ -s "$tmp" ] && status=1

# MPI only in the seams: decomposition/, io/ and the app front end.
bad=$(grep -rlE '#include[[:space:]]*[<"]mpi\.h[>"]' src | grep -vE '^src/app/')
[ -n "$bad" ] && { echo "<mpi.h> outside decomposition/, io/ and src/app/:"; echo "$bad"; status=1; }
# HDF5 only in the file formats.
bad=$(grep -rlE '#include[[:space:]]*[<"](hdf5|H5[A-Za-z]*)\.h[>"]' src decomposition)
[ -n "$bad" ] && { echo "HDF5 outside io/:"; echo "$bad"; status=1; }

[ $status = 0 ] && echo "ok: every part includes only the parts below it; MPI and HDF5 only in the seams"
exit $status
