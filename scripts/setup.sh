#!/usr/bin/env bash
# Installs what ibis needs on Debian 12 (run as root), idempotently: a second run with everything
# present only checks (a few hundred ms) and installs nothing.
#   - Debian packages (apt-get) listed below (mrpt-common: the recorded datasets the replay tests use)
#   - Python packages of scripts/requirements.txt into the virtual environment .venv/
set -euo pipefail
cd "$(dirname "$0")/.."

APT_PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libmrpt-nav-dev libmrpt-maps-dev libmrpt-obs-dev libmrpt-kinematics-dev libmrpt-bayes-dev
  libmrpt-topography-dev libmrpt-poses-dev libmrpt-math-dev libmrpt-config-dev libmrpt-io-dev
  libmrpt-serialization-dev libmrpt-system-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev
  liboctomap-dev octomap-tools libeigen3-dev libceres-dev libbullet-dev
  libgtest-dev libbenchmark-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  python3 python3-venv python3-pip
  zlib1g-dev mrpt-common
)

missing=()
for p in "${APT_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "[setup] installing Debian packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "[setup] error: missing packages and not root; run as root or install them: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "[setup] Debian packages: all present"
fi

# Python: a venv, because Debian 12's system Python refuses pip installs (PEP 668).
VENV=.venv
REQ=scripts/requirements.txt
STAMP="$VENV/.requirements.sha256"
want=$(sha256sum "$REQ" | cut -d' ' -f1)
if [ ! -x "$VENV/bin/python" ]; then
  echo "[setup] creating Python virtual environment $VENV"
  /usr/bin/python3 -m venv "$VENV"
fi
if [ ! -f "$STAMP" ] || [ "$(cat "$STAMP")" != "$want" ]; then
  echo "[setup] installing Python packages from $REQ"
  "$VENV/bin/pip" install --quiet --disable-pip-version-check -r "$REQ"
  echo "$want" > "$STAMP"
else
  echo "[setup] Python packages: all present"
fi
