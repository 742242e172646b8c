#!/bin/sh
# Debian packages for the voice path: espeak-ng (speech out, the spoken test set), sox (noise,
# speed and silence for the test set), libportaudio2 (sounddevice's microphone and speakers).
# Idempotent; installs only as root with apt-get, otherwise says what is missing and exits 0.
set -eu

PACKAGES="espeak-ng sox libportaudio2"

missing=""
for package in $PACKAGES; do
    dpkg-query -W -f='${Status}\n' "$package" 2>/dev/null | grep -q '^install ok installed' \
        || missing="$missing $package"
done

if [ -z "$missing" ]; then
    echo "install-voice: $PACKAGES already installed"
    exit 0
fi

if [ "$(id -u)" -ne 0 ] || ! command -v apt-get >/dev/null; then
    echo "install-voice: notice: missing Debian packages:$missing (run this script as root to install them)"
    exit 0
fi

export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# shellcheck disable=SC2086 - one word per package
apt-get install -y -qq --no-install-recommends $missing >/dev/null
echo "install-voice: installed$missing"
