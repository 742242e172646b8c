#!/bin/sh
# Install a Vulkan software renderer SAPIEN 3 can use (Mesa >= 25 lavapipe) on Debian 12.
# Debian bookworm's own Mesa 22 is not enough; bookworm-backports has Mesa 25.
# Idempotent; needs root. Exits quickly when already installed.
set -eu

have_new_mesa() {
    dpkg-query -W -f='${Status} ${Version}\n' mesa-vulkan-drivers 2>/dev/null \
        | grep -q '^install ok installed .*bpo' \
    && dpkg-query -W -f='${Status}\n' libvulkan1 2>/dev/null | grep -q '^install ok installed'
}

if have_new_mesa; then
    echo "install-render: mesa-vulkan-drivers (backports) and libvulkan1 already installed"
    exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
    echo "install-render: must run as root" >&2
    exit 1
fi

if ! grep -rqs 'bookworm-backports' /etc/apt/sources.list /etc/apt/sources.list.d/; then
    echo "install-render: adding bookworm-backports to apt sources"
    cat > /etc/apt/sources.list.d/bookworm-backports.sources <<'SRC'
Types: deb
URIs: http://deb.debian.org/debian
Suites: bookworm-backports
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
fi

export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends -t bookworm-backports mesa-vulkan-drivers libvulkan1
echo "install-render: installed $(dpkg-query -W -f='mesa-vulkan-drivers ${Version}' mesa-vulkan-drivers)"
