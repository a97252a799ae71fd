#!/bin/sh
# Physics and engine code must never talk to MPI: only decomposition/, io/ and src/app/main.cpp may.
root="$1"
bad=$(grep -rlE '#include[[:space:]]*[<"]mpi\.h[>"]' "$root/src" | grep -v "$root/src/app/main.cpp")
if [ -n "$bad" ]; then
  echo "MPI included outside decomposition/, io/ and the app front end:"; echo "$bad"; exit 1
fi
echo "ok: <mpi.h> only in seams"
