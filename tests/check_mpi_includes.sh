#!/bin/sh
# Physics and engine code must never talk to MPI: only decomposition/, io/ and the app front end
# (src/app/main.cpp and the command drivers *_command.cpp) may.
root="$1"
bad=$(grep -rlE '#include[[:space:]]*[<"]mpi\.h[>"]' "$root/src" | grep -vE "$root/src/app/(main|[a-z_]+_command)\.cpp")
if [ -n "$bad" ]; then
  echo "MPI included outside decomposition/, io/ and the app front end:"; echo "$bad"; exit 1
fi
echo "ok: <mpi.h> only in seams"
