#!/usr/bin/env bash
# Proves that gaze works as an installed package for a third party, out of the source tree:
#   1. `cmake --install` the current build into a fresh prefix; the installed text files must not
#      mention the source or build tree, nor the binaries carry a RUNPATH into them;
#   2. configure and build the plain-C example plugin (docs/examples/utility-example) and the C++ SDK
#      example (docs/examples/sdk-example) with find_package(gaze) against that prefix only;
#   3. run the installed gaze-validate on both plugins (skipped, loudly, while it is not built);
#   4. compile a C program with `pkg-config --cflags --libs gaze` against the installed gaze.h and
#      libgaze.so, load the example plugin, create it, score three views; check --modversion;
#   5. drive the same plugin from the installed Python package, and the installed simulated robot
#      (its shipped hand found in the install) lifting the coke can; validate that robot too.
# Everything is written under WORK (cleaned first). Run by CTest (tests/install/CMakeLists.txt).
#
# usage: install_test.sh SOURCE_DIR BUILD_DIR WORK_DIR C_COMPILER CXX_COMPILER VERSION PYTHON
#                        [SANITIZER_FLAGS]
set -euo pipefail

if [[ $# -lt 7 ]]; then
   echo "usage: $0 SOURCE_DIR BUILD_DIR WORK_DIR C_COMPILER CXX_COMPILER VERSION PYTHON [SANITIZER_FLAGS]" >&2
   exit 2
fi
SRC=$(cd "$1" && pwd)
BUILD=$(cd "$2" && pwd)
WORK=$3
CC_BIN=$4
CXX_BIN=$5
VERSION=$6
PYTHON=$7
SANITIZE=${8:-}

step() { printf '\n==== %s\n' "$*"; }
die() { printf 'FAILED: %s\n' "$*" >&2; exit 1; }

if [[ "$WORK" != "$BUILD"/* && ( "$WORK" == "$SRC" || "$WORK" == "$SRC"/* ) ]]; then
   die "refusing to write into the source tree: $WORK"
fi
rm -rf "$WORK"
mkdir -p "$WORK"
WORK=$(cd "$WORK" && pwd)
PREFIX=$WORK/prefix

# A plugin path or library path from the calling environment must not help: the install alone must do.
unset GAZE_PLUGIN_PATH GAZE_LIBRARY LD_LIBRARY_PATH PKG_CONFIG_PATH PYTHONPATH || true

FLAGS=()
if [[ -n "$SANITIZE" ]]; then
   echo "sanitizer build: the examples and the C program are built with: $SANITIZE"
   FLAGS=(-DCMAKE_C_FLAGS="$SANITIZE" -DCMAKE_CXX_FLAGS="$SANITIZE"
          -DCMAKE_MODULE_LINKER_FLAGS="$SANITIZE" -DCMAKE_EXE_LINKER_FLAGS="$SANITIZE"
          -DGAZE_PLUGIN_ALLOW_UNDEFINED=ON)
   # The plugins outlive nothing here; leak reports from dlopen'ed code are not this test's subject.
   export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0}
fi

step "1. cmake --install $BUILD --prefix $PREFIX"
cmake --install "$BUILD" --prefix "$PREFIX" > "$WORK/install.log" || { cat "$WORK/install.log"; die "cmake --install"; }
for f in include/gaze/gaze.h include/gaze/gaze_plugin.h include/gaze/ext/utility.h include/gaze/sdk/plugin.hpp \
         lib/libgaze.so lib/libgaze.so.0 "lib/libgaze.so.$VERSION" lib/gaze/plugins/libgaze_utility_random.so \
         lib/cmake/gaze/gazeConfig.cmake lib/cmake/gaze/gazeConfigVersion.cmake lib/cmake/gaze/gazeTargets.cmake \
         lib/cmake/gaze/gazePluginHelpers.cmake lib/pkgconfig/gaze.pc share/gaze/python/gaze/__init__.py; do
   [[ -e "$PREFIX/$f" ]] || die "the install lacks $f"
done
[[ -L "$PREFIX/lib/libgaze.so" && -L "$PREFIX/lib/libgaze.so.0" ]] || die "libgaze.so and libgaze.so.0 must be symlinks"
[[ $(readlink "$PREFIX/lib/libgaze.so.0") == "libgaze.so.$VERSION" ]] || die "libgaze.so.0 must point to libgaze.so.$VERSION"

# No installed text may name the source or build tree (the prefix itself lies under the build tree,
# so mentions of the prefix are allowed).
leaks=$(grep -rIoh -e "$SRC[^[:space:]\"';)]*" -e "$BUILD[^[:space:]\"';)]*" "$PREFIX" | grep -v "^$PREFIX" | sort -u || true)
[[ -z "$leaks" ]] || die "installed files refer to the source or build tree: $leaks"
while IFS= read -r -d '' elf; do
   if [[ "$(od -An -c -N4 "$elf" | tr -d ' ')" == '177ELF' ]]; then
      rpath=$(readelf -d "$elf" 2>/dev/null | grep -E 'RPATH|RUNPATH' || true)
      if [[ -n "$rpath" && ( "$rpath" == *"$SRC"* || "$rpath" == *"$BUILD"* ) ]]; then
         die "$elf has a run path into the build: $rpath"
      fi
   fi
done < <(find "$PREFIX" -type f -print0)
echo "install complete and free of source/build paths"

step "2a. the C example plugin (find_package(gaze) + gaze::abi)"
cmake -S "$SRC/docs/examples/utility-example" -B "$WORK/example-build" \
   -DCMAKE_PREFIX_PATH="$PREFIX" -DCMAKE_C_COMPILER="$CC_BIN" -DCMAKE_BUILD_TYPE=Release "${FLAGS[@]}" \
   > "$WORK/example-configure.log" 2>&1 || { cat "$WORK/example-configure.log"; die "configure the C example"; }
grep -q "gaze_DIR:PATH=$PREFIX/lib/cmake/gaze" "$WORK/example-build/CMakeCache.txt" \
   || die "the C example found another gaze than $PREFIX: $(grep gaze_DIR "$WORK/example-build/CMakeCache.txt")"
cmake --build "$WORK/example-build" || die "build the C example (warnings are errors)"
C_PLUGIN=$WORK/example-build/plugins/libexample_utility_height.so
[[ -f "$C_PLUGIN" ]] || die "no $C_PLUGIN"
cmake --install "$WORK/example-build" --prefix "$WORK/example-prefix" > /dev/null || die "install the C example"
[[ -f "$WORK/example-prefix/lib/gaze/plugins/libexample_utility_height.so" ]] || die "the C example installs to lib/gaze/plugins"

step "2b. the C++ SDK example plugin (find_package(gaze) + gaze_add_plugin + gaze::plugin_sdk)"
cmake -S "$SRC/docs/examples/sdk-example" -B "$WORK/sdk-example-build" \
   -DCMAKE_PREFIX_PATH="$PREFIX" -DCMAKE_CXX_COMPILER="$CXX_BIN" -DCMAKE_BUILD_TYPE=Release "${FLAGS[@]}" \
   > "$WORK/sdk-example-configure.log" 2>&1 || { cat "$WORK/sdk-example-configure.log"; die "configure the SDK example"; }
cmake --build "$WORK/sdk-example-build" || die "build the SDK example (warnings are errors)"
SDK_PLUGIN=$WORK/sdk-example-build/lib/gaze/plugins/libexample_utility_distance.so
[[ -f "$SDK_PLUGIN" ]] || die "no $SDK_PLUGIN"
for plugin in "$C_PLUGIN" "$SDK_PLUGIN"; do
   # (ASan adds __odr_asan.* markers beside instrumented globals.)
   exported=$(nm -D --defined-only "$plugin" | awk '{print $NF}' | grep -v '^__odr_asan' | sort -u | tr '\n' ' ')
   [[ "$exported" == "gaze_plugin_entry " ]] || die "$plugin must export only gaze_plugin_entry, exports: $exported"
done

step "3. gaze-validate on both plugins"
if [[ -x "$PREFIX/bin/gaze-validate" ]]; then
   for plugin in "$C_PLUGIN" "$SDK_PLUGIN"; do
      "$PREFIX/bin/gaze-validate" "$plugin" || die "gaze-validate $plugin"
   done
else
   echo "SKIPPED: $PREFIX/bin/gaze-validate is not installed (core/validator does not build it yet);"
   echo "         rerun this test once it exists: both plugins must pass."
fi

step "4. a C program against the installed gaze.h and libgaze.so (pkg-config gaze)"
export PKG_CONFIG_PATH=$PREFIX/lib/pkgconfig
modversion=$(pkg-config --modversion gaze) || die "pkg-config --modversion gaze"
[[ "$modversion" == "$VERSION" ]] || die "pkg-config --modversion gaze printed $modversion, expected $VERSION"
echo "pkg-config --modversion gaze: $modversion"
read -r -a PC_CFLAGS <<< "$(pkg-config --cflags gaze)"
read -r -a PC_LIBS <<< "$(pkg-config --libs gaze)"
[[ "${PC_CFLAGS[*]}" == *"-I$PREFIX/include"* ]] || die "pkg-config --cflags gaze: ${PC_CFLAGS[*]}"
read -r -a SAN <<< "$SANITIZE"
"$CC_BIN" -std=c11 -Wall -Wextra -Wpedantic -Werror "${SAN[@]}" "${PC_CFLAGS[@]}" \
   "$SRC/tests/install/load_example.c" -o "$WORK/load_example" "${PC_LIBS[@]}" -Wl,-rpath,"$PREFIX/lib" \
   || die "compile load_example.c against the install"
# Capture first: `ldd | grep -q` under pipefail fails whenever grep exits before ldd has written all.
linked=$(ldd "$WORK/load_example")
[[ "$linked" == *"libgaze.so.0 => $PREFIX/lib/libgaze.so.0"* ]] \
   || die "load_example does not use the installed libgaze: $(grep gaze <<< "$linked")"
"$WORK/load_example" "$C_PLUGIN" "$VERSION" || die "load_example"

step "5. the installed Python package"
if [[ -n "$SANITIZE" ]]; then
   echo "SKIPPED in a sanitizer build: python3 is not sanitized (tests/python preloads the runtime)."
elif ! command -v "$PYTHON" > /dev/null; then
   echo "SKIPPED: no Python interpreter $PYTHON"
else
   PYTHONPATH=$PREFIX/share/gaze/python GAZE_LIBRARY=$PREFIX/lib/libgaze.so.0 PYTHONDONTWRITEBYTECODE=1 \
   "$PYTHON" - "$C_PLUGIN" "$SDK_PLUGIN" "$PREFIX" <<'EOF' || die "the installed Python package"
import os
import sys

import gaze

c_plugin, sdk_plugin, prefix = sys.argv[1:4]
assert gaze.__file__.startswith(prefix), gaze.__file__
assert os.path.realpath(gaze.library_path()).startswith(prefix), gaze.library_path()
views = [((0.0, 0.0, 0.30), (1.0, 0.0, 0.0, 0.0)),
         ((0.1, 0.0, 0.55), (1.0, 0.0, 0.0, 0.0)),
         ((0.2, 0.0, 0.42), (1.0, 0.0, 0.0, 0.0))]
with gaze.Context() as ctx:  # the default search path: the plugins installed beside libgaze.so
    assert "gaze.utility.random" in [c.id for c in ctx.components()], ctx.plugin_search_path
    ctx.load_plugins(c_plugin)
    ctx.load_plugins(sdk_plugin)
    with ctx.create("org.example.utility.height", {"prefer": "low"}) as height:
        scores = height.evaluate(views)
    assert scores == [-0.30, -0.55, -0.42], scores
    with ctx.create("org.example.utility.distance", {"target_z": 0.5}) as distance:
        near = distance.evaluate(views)
    assert max(range(3), key=near.__getitem__) == 1, near
    try:
        ctx.create("org.example.utility.height", {"prefer": "sideways"})
    except gaze.ConfigError as e:
        assert "prefer" in str(e), e
    else:
        raise AssertionError("a bad config was accepted")
print("python: height", scores, "distance", [round(s, 4) for s in near])

# The installed simulated robot with its installed hand: the side power grasp lifts the coke can.
import json
hand_file = gaze.data_path(gaze.DEFAULT_HAND)
assert hand_file.startswith(prefix), hand_file
with open(hand_file) as f:
    joints = [l["joint"] for l in json.load(f)["links"] if "joint" in l and "coupling" not in l["joint"]]
closed = tuple(0.6 if abs(j.get("axis", [0, 0, 1])[2]) < 0.5 else 0.0 for j in joints)
turn = (-0.5, 0.5, -0.5, 0.5)  # fingers along world +x, palm normal along world -y
grasp = gaze.Grasp(trajectory=[gaze.Waypoint(gaze.Pose((-0.26, 0.047, 0.075), turn), (0.0,) * len(joints)),
                               gaze.Waypoint(gaze.Pose((-0.16, 0.047, 0.075), turn), closed)])
with gaze.Context() as ctx:
    robot = ctx.create("gaze.robot.sim")
    outcome = robot.execute(grasp)
assert outcome.lifted, outcome
with gaze.ObjectModel("coke") as can:
    can_mass = can.info["mass"]
print("python: the installed gaze.robot.sim lifted the %.3f kg can %.1f mm" % (can_mass, 1000 * outcome.lifted_height))
EOF
   "$PREFIX/bin/gaze-validate" "$PREFIX/lib/gaze/plugins/libgaze_robot_sim.so" --check robot-execute \
      || die "gaze-validate on the installed robot plugin (its hand from $PREFIX/share/gaze/hands)"
fi

step "install test passed"
