#!/usr/bin/env bash
# Install the build into a scratch prefix and compile a small program against
# it twice: through pkg-config and through the CMake package.
set -euo pipefail
build=$1; prefix=$2
rm -rf "$prefix"; mkdir -p "$prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
libdir=$(find "$prefix" -name leapflap.pc -printf '%h\n' | head -n 1)
export PKG_CONFIG_PATH="$libdir"
src=$(dirname "$0")/consumer.c
cc -std=c17 -Wall -Werror "$src" $(pkg-config --cflags --libs leapflap) -Wl,-rpath,"$prefix/lib" -o "$prefix/consumer_pc"
# a host program embedding the library: two models in two threads at once (pkg-config)
here=$(cd "$(dirname "$0")" && pwd)
ini="$here/../../examples/paper.ini"
cc -std=c17 -Wall -Werror "$here/embed_threads.c" $(pkg-config --cflags --libs leapflap) -pthread \
  -Wl,-rpath,"$libdir/.." -o "$prefix/embed_threads_pc"
"$prefix/embed_threads_pc" "$ini"
"$prefix/consumer_pc"
# a host program embedding the library: two models in two threads at once (pkg-config)
here=$(cd "$(dirname "$0")" && pwd)
ini="$here/../../examples/paper.ini"
cc -std=c17 -Wall -Werror "$here/embed_threads.c" $(pkg-config --cflags --libs leapflap) -pthread \
  -Wl,-rpath,"$libdir/.." -o "$prefix/embed_threads_pc"
"$prefix/embed_threads_pc" "$ini"
mkdir -p "$prefix/cmake-consumer"
cat > "$prefix/cmake-consumer/CMakeLists.txt" <<CM
cmake_minimum_required(VERSION 3.25)
project(consumer C)
find_package(leapflap REQUIRED)
add_executable(consumer_cmake $(realpath "$src"))
target_link_libraries(consumer_cmake PRIVATE leapflap::leapflap)
find_package(Threads REQUIRED)
add_executable(embed_threads_cmake $here/embed_threads.c)
target_link_libraries(embed_threads_cmake PRIVATE leapflap::leapflap Threads::Threads)
CM
cmake -S "$prefix/cmake-consumer" -B "$prefix/cmake-consumer/build" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$prefix/cmake-consumer/build" >/dev/null
LD_LIBRARY_PATH="$libdir/.." "$prefix/cmake-consumer/build/consumer_cmake"
LD_LIBRARY_PATH="$libdir/.." "$prefix/cmake-consumer/build/embed_threads_cmake" "$ini"
n=4
# the Python package under the prefix's site-packages (when it was built: python3 with
# cffi and numpy), run from elsewhere so that the source tree is not on the path
pydir=$(find "$prefix" -type d -name leapflap -path '*site-packages*' | head -n 1)
if [ -n "$pydir" ]; then
  (cd "$prefix" && PYTHONPATH="$(dirname "$pydir")" /usr/bin/python3 - "$ini" <<'PY'
import os, sys, threading
import leapflap
assert leapflap.__file__.startswith(os.getcwd()), leapflap.__file__  # the installed copy
ms = [leapflap.Model(sys.argv[1], set={"spring.stiffness_Nm_per_radian": k}) for k in (1.5, 2.5)]
serial = [m.leap_json() for m in ms]
out = [None, None]
ts = [threading.Thread(target=lambda i=i: out.__setitem__(i, ms[i].leap_json())) for i in range(2)]
[t.start() for t in ts]; [t.join() for t in ts]
assert out == serial and serial[0] != serial[1]
print("installed python: two models in two threads equal their serial runs")
PY
  )
  n=5
fi
echo "install test: $n passed, 0 failed"
