#!/usr/bin/env bash
# Runs a test binary on a real Linux kernel with SocketCAN and vcan0, under
# qemu-system-x86_64 (KVM when /dev/kvm is usable, software emulation else).
#
#   run_in_qemu.sh --cache DIR [--timeout SECONDS] -- BINARY [ARGS...]
#
# 1. The kernel: the image package Debian's linux-image-amd64 depends on
#    (linux-image-6.1.*-amd64) is fetched with `apt-get download` into DIR
#    and unpacked with `dpkg -x` (no install). DVLC_VCAN_KERNEL_DEB may name
#    a .deb to use instead.
# 2. A busybox initramfs: busybox-static, the modules can, can-raw, can-dev,
#    vcan (loaded in that order; .ko.xz/.ko.zst decompressed here), the
#    binary with the shared libraries ldd lists, and an init script that
#    creates vcan0, runs the binary with DVLC_REQUIRE_VCAN=1, prints
#    "DVLC_VCAN_RESULT rc=N" and powers off.
# 3. qemu exits 0 whatever the guest did, so the verdict is the marker line
#    read from the serial console.
#
# Exit: the binary's exit code; 77 (skipped, reason on stdout) when qemu, a
# tool or the kernel package cannot be had; 1 when the guest gave no marker.
set -euo pipefail

SKIP=77
cache=""
timeout_s=240
while [[ $# -gt 0 ]]; do
  case "$1" in
    --cache) cache="$2"; shift 2 ;;
    --timeout) timeout_s="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "run_in_qemu.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[[ $# -ge 1 && -n "$cache" ]] || { echo "usage: $0 --cache DIR [--timeout S] -- BINARY [ARGS...]" >&2; exit 2; }
binary="$(readlink -f "$1")"; shift
test_args=("$@")
[[ -x "$binary" ]] || { echo "run_in_qemu.sh: $binary is not an executable (build it first)" >&2; exit 2; }

skip() { echo "SKIPPED: $*"; exit "$SKIP"; }
start_ns=$(date +%s%N)

for tool in qemu-system-x86_64 cpio gzip dpkg ldd timeout; do
  command -v "$tool" >/dev/null || skip "$tool not found (apt-get install qemu-system-x86 cpio dpkg)"
done
busybox=""
for b in /bin/busybox /usr/bin/busybox; do
  if [[ -x "$b" ]] && ! ldd "$b" >/dev/null 2>&1; then busybox="$b"; break; fi  # static only
done
[[ -n "$busybox" ]] || skip "no statically linked busybox (apt-get install busybox-static)"

mkdir -p "$cache"
cache="$(readlink -f "$cache")"

# ---- 1. kernel -------------------------------------------------------------
deb="${DVLC_VCAN_KERNEL_DEB:-}"
if [[ -z "$deb" ]]; then
  # A kernel fetched by an earlier run is reused (apt-cache is slow).
  deb="$(ls "$cache"/linux-image-*-amd64_*.deb 2>/dev/null | head -n1 || true)"
fi
if [[ -z "$deb" ]]; then
  pkg="$(apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/ {print $2; exit}')" || true
  [[ -n "$pkg" ]] || skip "apt-cache does not know linux-image-amd64 (not Debian, or no package lists: apt-get update)"
  if [[ -z "$deb" ]]; then
    echo "run_in_qemu.sh: downloading $pkg into $cache"
    (cd "$cache" && apt-get download "$pkg" >"$cache/download.log" 2>&1) ||
      skip "apt-get download $pkg failed: $(tail -n1 "$cache/download.log")"
    deb="$(ls "$cache"/"${pkg}"_*.deb 2>/dev/null | head -n1 || true)"
    [[ -n "$deb" ]] || skip "apt-get download $pkg left no .deb in $cache"
  fi
fi
kdir="$cache/kernel-$(basename "$deb" .deb)"
if [[ ! -f "$kdir/.unpacked" ]]; then
  rm -rf "$kdir"
  mkdir -p "$kdir"
  dpkg -x "$deb" "$kdir" || skip "dpkg -x $deb failed"
  touch "$kdir/.unpacked"
fi
vmlinuz="$(ls "$kdir"/boot/vmlinuz-* 2>/dev/null | head -n1 || true)"
[[ -n "$vmlinuz" ]] || skip "no /boot/vmlinuz-* in $deb"
moddir="$(ls -d "$kdir"/lib/modules/* 2>/dev/null | head -n1 || true)"
[[ -n "$moddir" ]] || skip "no /lib/modules in $deb"

# ---- 2. initramfs ----------------------------------------------------------
work="$(mktemp -d "$cache/run.XXXXXX")"
trap 'rm -rf "$work"' EXIT
root="$work/root"
mkdir -p "$root"/{bin,proc,sys,dev,tmp,modules,test}
cp "$busybox" "$root/bin/busybox"
for applet in sh mount insmod ip poweroff echo cat sleep mkdir sync; do
  ln -s busybox "$root/bin/$applet"
done
for m in can can-raw can-dev vcan; do
  f="$(find "$moddir" -name "$m.ko" -o -name "$m.ko.xz" -o -name "$m.ko.zst" -o -name "$m.ko.gz" | head -n1)"
  [[ -n "$f" ]] || skip "module $m not in $(basename "$moddir")"
  case "$f" in
    *.xz) xz -dc "$f" >"$root/modules/$m.ko" ;;
    *.zst) zstd -qdc "$f" >"$root/modules/$m.ko" ;;
    *.gz) gzip -dc "$f" >"$root/modules/$m.ko" ;;
    *) cp "$f" "$root/modules/$m.ko" ;;
  esac
done
cp "$binary" "$root/test/"
# Debug info only slows the initramfs down.
if command -v strip >/dev/null; then strip --strip-debug "$root/test/$(basename "$binary")" 2>/dev/null || true; fi
# Shared libraries, at the paths the dynamic loader looks for them.
while read -r lib; do
  [[ -f "$lib" ]] || continue
  mkdir -p "$root$(dirname "$lib")"
  cp -L "$lib" "$root$lib"
done < <(ldd "$binary" | awk '{ for (i = 1; i <= NF; i++) if ($i ~ /^\//) print $i }')
name="$(basename "$binary")"
args=""
for a in "${test_args[@]}"; do args+=" '${a//\'/}'"; done
cat >"$root/init" <<EOF
#!/bin/sh
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev 2>/dev/null
for m in can can-raw can-dev vcan; do
  insmod /modules/\$m.ko || echo "DVLC_VCAN_MODULE_FAILED \$m"
done
ip link set lo up
ip link add dev vcan0 type vcan || echo "DVLC_VCAN_SETUP_FAILED add"
ip link set vcan0 mtu 72 || echo "DVLC_VCAN_SETUP_FAILED mtu"
ip link set up vcan0 || echo "DVLC_VCAN_SETUP_FAILED up"
echo "DVLC_VCAN_START"
cd /test
DVLC_REQUIRE_VCAN=1 ./$name$args
echo "DVLC_VCAN_RESULT rc=\$?"
sync
poweroff -f
EOF
chmod +x "$root/init"
(cd "$root" && find . | cpio -o -H newc --quiet | gzip -1) >"$work/initrd.gz"

# ---- 3. boot ---------------------------------------------------------------
accel=(-accel tcg)
if [[ -r /dev/kvm && -w /dev/kvm ]]; then accel=(-accel kvm -cpu host); fi
log="$cache/last-run.log"
prep_ns=$(date +%s%N)
echo "run_in_qemu.sh: initramfs $(du -h "$work/initrd.gz" | cut -f1) ready in $(( (prep_ns - start_ns) / 1000000 )) ms"
echo "run_in_qemu.sh: booting $(basename "$vmlinuz") with $name (${accel[1]}), timeout ${timeout_s}s"
set +e
timeout --foreground "$timeout_s" qemu-system-x86_64 "${accel[@]}" -nographic -no-reboot -m 512 -smp 1 \
  -kernel "$vmlinuz" -initrd "$work/initrd.gz" \
  -append "console=ttyS0 panic=-1 quiet" </dev/null 2>&1 | tr -d '\r' | tee "$log"
qemu_rc=${PIPESTATUS[0]}
set -e
end_ns=$(date +%s%N)
elapsed="$(( (end_ns - start_ns) / 1000000000 )).$(( (end_ns - start_ns) / 100000000 % 10 ))"
rc_line="$(grep -a -o 'DVLC_VCAN_RESULT rc=[0-9]*' "$log" | tail -n1 || true)"
if [[ -z "$rc_line" ]]; then
  echo "run_in_qemu.sh: no result marker on the serial console (qemu exit $qemu_rc; 124 = timed out); log: $log"
  exit 1
fi
rc="${rc_line##*=}"
boot_ms=$(( (end_ns - prep_ns) / 1000000 ))
echo "run_in_qemu.sh: guest test exit code $rc; qemu boot+test+poweroff ${boot_ms} ms, total ${elapsed}s (log: $log)"
exit "$rc"
