#!/usr/bin/env bash
# CTest install_embed: cmake --install of this build into a temporary
# prefix, then examples/embed configured against it alone (find_package
# through CMAKE_PREFIX_PATH), built, and run on the tiny_container fixture:
# the CPU render and the GPU render, which must agree. Reuses the built tree;
# only the two small example programs are compiled.
# usage: embed_test.sh BUILD_DIR SOURCE_DIR CONTAINER CXX [LINK_FLAGS]
set -euo pipefail
build="$1" source="$2" container="$3" cxx="$4" link_flags="${5:-}"
work="$(mktemp -d "${TMPDIR:-/tmp}/wtex_embed.XXXXXX")"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in include/wavetex/wavetex.h include/wavetex/vulkan.h lib/cmake/wavetex/wavetexConfig.cmake \
         lib/cmake/wavetex/wavetexConfigVersion.cmake bin/wtex-export bin/wtex-view share/doc/wavetex/README.md; do
  test -e "$prefix/$f" || { echo "install_embed: $prefix/$f was not installed"; exit 1; }
done
# Only the public headers are installed.
if find "$prefix/include" -name '*.h' | grep -v '/include/wavetex/'; then
  echo "install_embed: internal headers installed"; exit 1
fi

# The example sees the prefix only; the compiler (and the sanitizer link
# flags of a sanitizer build, whose libraries need the runtime) are this build's.
cmake -S "$source/examples/embed" -B "$work/example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_EXE_LINKER_FLAGS="$link_flags" \
      > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/example" > "$work/build.log" || { cat "$work/build.log"; exit 1; }

"$work/example/embed_cpu" "$container" 2 "$work/cpu.ppm"
"$work/example/embed_gpu" "$container" 2 "$work/gpu.ppm" --validation
test -s "$work/cpu.ppm" && test -s "$work/gpu.ppm"
# A version the package does not agree with is refused.
if cmake -S "$source/examples/embed" -B "$work/wrong" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
         -DCMAKE_CXX_COMPILER="$cxx" -DWTEX_EMBED_VERSION=9.0 > "$work/wrong.log" 2>&1; then
  echo "install_embed: find_package(wavetex 9.0) succeeded"; exit 1
fi
echo "install_embed: installed, example built and both renders agree"
