#!/usr/bin/env bash
# Installs the Debian 12 packages xform's build, tests and benchmarks need, and only those that
# are missing (checked with dpkg -s). Run as root (or with sudo available) on Debian 12; on a
# machine that has everything it does nothing, and never touches the network.
#
#   scripts/install-deps.sh            # everything below
#   XFORM_DEPS="cmake g++" scripts/install-deps.sh   # a subset
set -euo pipefail

default_packages=(
    cmake ninja-build g++            # build
    libglm-dev                       # tests (cross-check) and benchmarks (the peer)
    libgtest-dev libgmock-dev        # conformance suite
    libbenchmark-dev                 # benchmarks
    clang-16 libclang-rt-16-dev      # second compiler, sanitizers
    libc++-16-dev libc++abi-16-dev   # libc++ builds
    python3                          # benchmark table
    pkgconf                          # pkg-config, for the packaging.pkgconfig case
    doxygen                          # API reference (the docs target, ctest docs.doxygen)
)
if [[ -n "${XFORM_DEPS:-}" ]]; then
    read -r -a packages <<<"${XFORM_DEPS}"
else
    packages=("${default_packages[@]}")
fi

if ! command -v dpkg >/dev/null 2>&1; then
    echo "install-deps: no dpkg (not Debian); install the equivalents of: ${packages[*]}" >&2
    exit 0
fi

missing=()
for p in "${packages[@]}"; do
    status=$(dpkg -s "$p" 2>/dev/null || true)
    if [[ $status != *"Status: install ok installed"* ]]; then
        missing+=("$p")
    fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
    echo "install-deps: all ${#packages[@]} packages present"
    exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=()
if [[ $(id -u) -ne 0 ]]; then
    if command -v sudo >/dev/null 2>&1; then
        sudo=(sudo)
    else
        echo "install-deps: missing packages (${missing[*]}) and not root; run as root" >&2
        exit 1
    fi
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
