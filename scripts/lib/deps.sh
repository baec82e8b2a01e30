# SPDX-License-Identifier: MIT
# Sourced by the scripts of scripts/: checks (and as root installs) the Debian packages silt's
# build needs, and parses the --quick option of the validation and sweep scripts. Not meant to
# be run on its own.

# Debian 12 packages for: compiler (g++, whose libgomp only the minimal-kernel benchmark uses),
# build tools, Eigen 3.4, Catch2 2.13 (tests), Google Benchmark (bench/), zlib (the examples'
# --frame-encoding zlib; the library itself needs only Eigen). None of their CMake configs needs pkg-config.
silt_deps=(g++ cmake make libeigen3-dev catch2 libbenchmark-dev zlib1g-dev)
# What the test command needs beyond the build: VTK 9's Python reader, with which
# tests/io/read_frames.py reads the examples' frames (reported skipped without it).
silt_test_deps=(python3-vtk9)
# silt::distributed (SILT_WITH_MPI=ON) and its mpirun tests: OpenMPI's headers and launcher.
silt_mpi_deps=(libopenmpi-dev openmpi-bin)

# Prints a phase heading.
silt_phase() {
  printf '\n==> %s\n' "$*"
}

# Installs the packages of silt_deps that are missing: with apt-get when root, otherwise prints
# the command to run and returns 1.
silt_ensure_deps() {
  silt_phase "Checking build dependencies: ${silt_deps[*]}"
  if ! command -v dpkg-query >/dev/null 2>&1; then
    echo "dpkg-query not found (not Debian?): make sure these are installed: ${silt_deps[*]}"
    return 0
  fi
  local missing=() pkg
  for pkg in "${silt_deps[@]}"; do
    # -W alone also succeeds for removed packages whose config files remain; ask for the state.
    if [[ "$(dpkg-query -W -f='${db:Status-Status}' "$pkg" 2>/dev/null)" != installed ]]; then
      missing+=("$pkg")
    fi
  done
  if ((${#missing[@]} == 0)); then
    echo "all installed"
    return 0
  fi
  echo "missing: ${missing[*]}"
  silt_install "${missing[@]}"
}

# silt_install PACKAGE...: installs them with apt-get when root, otherwise prints the command to
# run and returns 1.
silt_install() {
  if ((EUID != 0)); then
    echo "error: not root, so not installing $*. Run as root:" >&2
    echo "  apt-get update && apt-get install -y --no-install-recommends $*" >&2
    return 1
  fi
  silt_phase "Installing $*"
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$@"
}

# For the scripts that draw figures: gnuplot (from any of Debian's gnuplot packages; gnuplot-nox
# when there is none) and Debian's /usr/bin/python3, installed as silt_install does.
silt_ensure_plot_tools() {
  local missing=()
  command -v gnuplot >/dev/null 2>&1 || missing+=(gnuplot-nox)
  [[ -x /usr/bin/python3 ]] || missing+=(python3)
  if ((${#missing[@]} > 0)); then
    echo "missing: ${missing[*]}"
    silt_install "${missing[@]}"
  fi
}

# silt_parse_quick SCRIPT ARGS...: the arguments of a script whose one option is --quick. Sets
# quick=1 when it is given (0 otherwise); -h or --help prints SCRIPT's header comment and exits 0;
# anything else is an error (exit 2).
silt_parse_quick() {
  local script="$1" arg
  shift
  quick=0
  for arg in "$@"; do
    case "$arg" in
      --quick) quick=1 ;;
      -h | --help)
        sed -n '3,/^set -euo/p' "$script" | sed '$d; s/^# \{0,1\}//'
        exit 0
        ;;
      *)
        echo "$(basename "$script"): unknown argument '$arg' (usage: [--quick])" >&2
        exit 2
        ;;
    esac
  done
}
