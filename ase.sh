#!/usr/bin/env bash
# The project's two commands (README): set up the environment from environment.lock when needed, then
#   ./ase.sh regenerate [runner options]   run every notebook, regenerate figures/ and REPRODUCTION.md
#   ./ase.sh test [pytest options]         unit tests + full regeneration compared with the committed figures/
#   ./ase.sh book                          the readers' edition: build/book/ from the last run's executed notebooks
# The virtual environment lives in .venv/ and is rebuilt whenever environment.lock changes.
set -euo pipefail
cd "$(dirname "$0")"

venv=.venv
stamp="$venv/.environment.lock.sha256"

find_python() {
    for candidate in "${PYTHON:-}" python3.11 python3; do
        [ -n "$candidate" ] || continue
        if command -v "$candidate" >/dev/null 2>&1 &&
           "$candidate" -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))' 2>/dev/null; then
            echo "$candidate"; return 0
        fi
    done
    echo "error: Python 3.11 is required (set PYTHON=/path/to/python3.11)" >&2
    return 1
}

# The installer: uv (pinned and hash-checked in installer.lock; installed by the venv's own pip, beside the
# environment, not in it) puts the locked packages in place several times faster than pip on a fresh machine; pip
# installs the same lock, with the same hash checks, when uv cannot be had or fails, or with ASE_INSTALLER=pip.
install_lock() {
    if [ "${ASE_INSTALLER:-uv}" != pip ] &&
       "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --require-hashes --no-deps \
           --target "$venv/.installer" -r installer.lock 2> >(grep -v "^WARNING: Location" >&2) &&
       UV_PYTHON_DOWNLOADS=never "$venv/.installer/bin/uv" pip install --quiet --python "$venv/bin/python" \
           --require-hashes --no-deps --compile-bytecode --link-mode copy -r environment.lock &&
       UV_PYTHON_DOWNLOADS=never "$venv/.installer/bin/uv" pip install --quiet --python "$venv/bin/python" \
           --no-deps --no-build-isolation --link-mode copy -e .; then
        return 0
    fi
    [ "${ASE_INSTALLER:-uv}" = pip ] || echo "uv did not install environment.lock: installing it with pip" >&2
    rm -rf "$venv"
    "$1" -m venv "$venv"
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --require-hashes --no-deps \
        -r environment.lock 2> >(grep -v "^WARNING: Location" >&2)
    # aselib itself, editable; its build backend (setuptools) comes from the lock, so no unpinned download.
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
}

setup() {
    local want
    want=$(sha256sum environment.lock | cut -d' ' -f1)
    if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ] && [ -x "$venv/bin/python" ]; then
        return 0
    fi
    local python
    python=$(find_python)
    echo "setting up $venv from environment.lock (hashes verified) ..." >&2
    rm -rf "$venv"
    "$python" -m venv "$venv"
    install_lock "$python"
    echo "$want" > "$stamp"
}

# Debian packages of the readers' edition: chromium (its browser test) and libjs-mathjax (its math, served from
# the site itself). Installed with apt-get when missing and run as root (CI runs as root on a bare machine).
SYSTEM_PACKAGES="chromium:/usr/bin/chromium libjs-mathjax:/usr/share/javascript/mathjax/MathJax.js"

system_packages() {
    local missing=() entry
    for entry in $SYSTEM_PACKAGES; do
        [ -e "${entry#*:}" ] || missing+=("${entry%%:*}")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "installing Debian package(s) ${missing[*]}: apt-get update && apt-get install -y ${missing[*]} ..." >&2
        if ! { DEBIAN_FRONTEND=noninteractive apt-get update -qq &&
               DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null; }; then
            echo "error: apt-get could not install ${missing[*]} (needed by ./ase.sh book and its browser test)" >&2
            return 1
        fi
    else
        echo "error: Debian package(s) ${missing[*]} missing (needed by ./ase.sh book and its browser test);" \
             "install them as root: apt-get install -y ${missing[*]} (./ase.sh setup does it when run as root)" >&2
        return 1
    fi
}

# numba compiles the strain-beam kernels, the BWB's flight residual kernel and the MPC step kernel on first use
# (about 26, 85 and 2 s of CPU, measured 2026-12-20) and caches the machine code beside the source; do it here, once
# per environment and kernel source (numba's cache is keyed by the file's time stamp and size, so a checkout that
# rewrites a file needs it again; the flight kernel calls the strain-beam one, so its compilation drops its own cache
# first), so that no notebook or test pays for it. The strain-beam and flight kernels' real specialisations (and the
# step loop) and their complex ones compile in two processes at once, their cache writes locked against each other,
# and a third process checks that every specialisation then loads from the cache (aselib.aircraft.bwb.compiled).
compile_kernels() {
    local kernels="aselib/structures/_strain_kernels.py aselib/aircraft/bwb/_flight_kernels.py"
    kernels="$kernels aselib/control/_mpc_kernels.py"
    local want
    # shellcheck disable=SC2086
    want="$(sha256sum environment.lock $kernels | cut -d' ' -f1 | tr '\n' ' ')$(stat -c %Y $kernels | tr '\n' ' ')"
    if [ "$(cat "$venv/.kernels.stamp" 2>/dev/null)" != "$want" ]; then
        # the MPC kernel is independent of the other two: it compiles in a process of its own meanwhile
        local mpc failed=0
        "$venv/bin/python" -m aselib.control.mpc & mpc=$!
        "$venv/bin/python" -m aselib.aircraft.bwb.compiled --set-up || failed=1
        wait "$mpc" || failed=1
        [ "$failed" -eq 1 ] && return 1
        echo "$want" > "$venv/.kernels.stamp"
    fi
}

command=${1:-}
[ $# -gt 0 ] && shift
case "$command" in
    regenerate) setup; compile_kernels; exec "$venv/bin/python" -m aselib.pipeline.reproduce "$@" ;;
    # the Debian packages (when missing: apt-get's downloads) are installed while the environment is set up; one
    # BLAS/OpenMP thread in the test process: the session regenerates the notebooks in two kernels beside the unit
    # tests, and multi-threaded BLAS in several processes on two cores is many times slower than one thread each
    test)       system_packages & packages=$!
                setup; compile_kernels; wait "$packages"
                for v in OMP_NUM_THREADS OPENBLAS_NUM_THREADS MKL_NUM_THREADS NUMBA_NUM_THREADS RAYON_NUM_THREADS; do
                    export "$v=${!v:-1}"
                done
                exec "$venv/bin/python" -m pytest "$@" ;;
    book)       setup; system_packages; exec "$venv/bin/python" -m aselib.pipeline.book "$@" ;;
    setup)      system_packages & packages=$!
                setup; compile_kernels; wait "$packages" ;;
    *) echo "usage: ./ase.sh regenerate [runner options] | test [pytest options] | book [--out DIR] | setup" >&2
       exit 2 ;;
esac
