#!/usr/bin/env bash
# The installed package from the outside (tests/package.cmake):
#   package_test.sh BUILD_DIR SOURCE_DIR WORK_DIR CMAKE_GENERATOR C_COMPILER EXTRA_C_FLAGS
# 1. cmake --install of BUILD_DIR into WORK_DIR/prefix;
# 2. examples/controller (a copy) against it with CMAKE_PREFIX_PATH: builds, runs, settles;
#    a rebuild with nothing changed runs no eomgen; a parameter changed in the copy's
#    cartpole.def regenerates the C (its default_params) and the program prints the new value;
#    the example in float (REAL float) builds against the installed float runtime and settles;
# 3. the same example through add_subdirectory of SOURCE_DIR (the in-tree runtime and templates;
#    the generator imported through EOMGEN_EXECUTABLE, so that the test does not rebuild it);
# 4. the installed eomgen, with the prefix moved, reads the templates installed beside it (a
#    marker added to them appears in its output);
# 5. the installed eomsim-def on the user's model file.
# EXTRA_C_FLAGS: the sanitizer flags of BUILD_DIR, which its installed libraries need.
set -u
build=$1 src=$2 work=$3 generator=$4 cc=$5 cflags=$6
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
t0=$SECONDS
took() { echo "$1: $((SECONDS - t0)) s"; t0=$SECONDS; }
rm -rf "$work" && mkdir -p "$work" || exit 1
export ASAN_OPTIONS=detect_leaks=0

cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" 2>&1 ||
    { cat "$work/install.log"; echo "FAIL: install"; exit 1; }
for f in bin/eomgen bin/eomsim bin/eomsim-def bin/eom-plot include/eomgen/eom_model.h \
         include/eomgen/eom_stepper.h share/eomgen/templates/model.c.in \
         lib/cmake/eomgen/eomgenConfig.cmake lib/cmake/eomgen/eomgenConfigVersion.cmake; do
    [ -e "$work/prefix/$f" ] || fail "not installed: $f"
done
took install

configure() { # build_dir build_type cmake-args...
    local dir=$1 type=$2
    shift 2
    cmake -S "$work/example" -B "$dir" -G "$generator" -DCMAKE_C_COMPILER="$cc" -DCMAKE_BUILD_TYPE="$type" \
          -DCMAKE_C_FLAGS="$cflags" -DCMAKE_EXE_LINKER_FLAGS="$cflags" "$@" >"$dir.configure.log" 2>&1 ||
        { cat "$dir.configure.log"; return 1; }
}
build_it() { # build_dir log
    cmake --build "$1" --parallel 2 --target controller --verbose >"$2" 2>&1 || { cat "$2"; return 1; }
}

# 2. against the installed package
cp -r "$src/examples/controller" "$work/example"
if configure "$work/installed" Release -DCMAKE_PREFIX_PATH="$work/prefix" && build_it "$work/installed" "$work/build1.log"; then
    out=$("$work/installed/controller") || fail "installed: the controller did not settle: $out"
    grep -q "$work/prefix/bin/eomgen .*--templates $work/prefix/share/eomgen/templates" "$work/build1.log" ||
        fail "installed: the first build did not run the installed eomgen on the installed templates"
    build_it "$work/installed" "$work/build2.log"
    ! grep -q "eomgen: generating" "$work/build2.log" || fail "installed: a rebuild with nothing changed ran eomgen again"
    # a heavier pole tip: the generated defaults and the program follow the model file
    sed -i 's/^  parameter mp = 0.1 /  parameter mp = 0.25/' "$work/example/cartpole.def"
    grep -q "parameter mp = 0.25" "$work/example/cartpole.def" || fail "test set-up: the edit did not apply"
    if build_it "$work/installed" "$work/build3.log"; then
        grep -q "p->mp = 0.25;" "$work/installed/eomgen/controller_cartpole/cartpole.c" ||
            fail "installed: cartpole.c was not regenerated after the edit"
        out=$("$work/installed/controller") || fail "installed: after the edit the controller did not settle: $out"
        echo "$out" | grep -q "mp = 0.25," || fail "installed: the rebuilt controller does not use the new mp: $out"
    else
        fail "installed: the rebuild after the edit failed"
    fi
    sed -i 's/^  parameter mp = 0.25/  parameter mp = 0.1 /' "$work/example/cartpole.def"
else
    fail "installed: the example did not configure or build"
fi
# REAL float: eomgen --real float and the installed eomgen::runtime_float
if configure "$work/installed-float" Release -DCMAKE_PREFIX_PATH="$work/prefix" -DCONTROLLER_REAL=float &&
   build_it "$work/installed-float" "$work/build-float.log"; then
    out=$("$work/installed-float/controller") || fail "installed, float: the controller did not settle: $out"
    echo "$out" | grep -q "^cartpole (float)" || fail "installed, float: the program is not in float: $out"
    grep -q -- "--real float" "$work/build-float.log" && grep -q "libeom_runtime_float.a" "$work/build-float.log" ||
        fail "installed, float: not generated with --real float, or not linked with the float runtime"
else
    fail "installed, float: the example did not configure or build"
fi
took "find_package"

# 3. through add_subdirectory of the source tree (unoptimized: the runtime is compiled here)
if configure "$work/subdir" Debug -DEOMGEN_SOURCE_DIR="$src" -DEOMGEN_EXECUTABLE="$work/prefix/bin/eomgen" &&
   build_it "$work/subdir" "$work/build-subdir.log"; then
    out=$("$work/subdir/controller") || fail "add_subdirectory: the controller did not settle: $out"
    grep -q -- "--templates $src/templates" "$work/build-subdir.log" ||
        fail "add_subdirectory: eomgen did not run on the source tree's templates"
    grep -q "eomgen/runtime/libeom_runtime.a" "$work/build-subdir.log" && ! grep -q "$work/prefix/lib/libeom_runtime" "$work/build-subdir.log" ||
        fail "add_subdirectory: the controller was not linked with the runtime built in the tree"
else
    fail "add_subdirectory: the example did not configure or build"
fi
took add_subdirectory

# 4. the installed eomgen finds the templates installed beside it, wherever the prefix is
mv "$work/prefix" "$work/moved"
mkdir -p "$work/elsewhere" && cp "$work/example/cartpole.def" "$work/elsewhere/"
sed -i '1i /* package_test: the installed template */' "$work/moved/share/eomgen/templates/model.h.in"
if (cd "$work/elsewhere" && "$work/moved/bin/eomgen" -o out cartpole.def); then
    head -n 1 "$work/elsewhere/out/cartpole.h" | grep -q "package_test: the installed template" ||
        fail "the moved installed eomgen did not read its own templates"
else
    fail "the moved installed eomgen failed"
fi

# 5. the installed eomsim-def on the user's model file: released at th = 0.2 from the upright with
# F = 0, the pole falls further (th(1 s) > 0.2: the upright is unstable)
if EOMSIM_CACHE=$work/cache EOMSIM_CFLAGS="-O1 $cflags" "$work/moved/bin/eomsim-def" "$work/elsewhere/cartpole.def" \
       --method rk4 --h 1e-3 --t-end 1 --every 1000 >"$work/run.csv" 2>"$work/run.err"; then
    awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "th") c = i; next }
             { last = $c } END { exit !(c && last > 0.2) }' "$work/run.csv" ||
        fail "eomsim-def: the pole did not fall: $(cat "$work/run.csv")"
else
    cat "$work/run.err"
    fail "the installed eomsim-def failed"
fi

took "templates, eomsim-def"
[ $failures -eq 0 ] && echo "package: all checks passed"
[ $failures -eq 0 ]
