#!/bin/bash
# make install's layout: `cmake --install BUILD` into a temporary DESTDIR with
# prefix /usr/local; binaries, prompts, example configuration and units in
# place, ExecStart pointing at the prefix; then `systemd-analyze verify` on the
# installed units when systemd-analyze exists (skipped with the reason otherwise).
set -euo pipefail
build=${1:?usage: check_install_layout.sh BUILD_DIR}
dest=$(mktemp -d)
trap 'rm -rf "$dest"' EXIT
DESTDIR="$dest" cmake --install "$build" --prefix /usr/local > "$dest.log" 2>&1 || { cat "$dest.log"; rm -f "$dest.log"; exit 1; }
rm -f "$dest.log"
root="$dest/usr/local"
fail=0
need() { if [ ! -e "$root/$1" ]; then echo "missing: $1"; fail=1; fi; }
for b in dvlcd dvlc dvlc-world; do need "bin/$b"; done
for f in share/dvlc/prompts/exploration_selection.txt share/dvlc/prompts/single_view_grounding.txt \
         share/dvlc/config/team.yaml share/dvlc/config/cyclonedds.xml \
         share/dvlc/config/robots/drone0_sim.yaml share/dvlc/config/robots/manipulator2_hardware.yaml \
         lib/systemd/system/dvlcd.service lib/systemd/system/dvlcd@.service lib/systemd/system/dvlc-world.service \
         share/dvlc/systemd/can-link.conf.example; do
  need "$f"
done
[ "$fail" = 0 ] || { echo "install layout incomplete"; exit 1; }
grep -q '^ExecStart=/usr/local/bin/dvlcd --config /etc/dvlc/robot.yaml$' "$root/lib/systemd/system/dvlcd.service" \
  || { echo "dvlcd.service ExecStart does not point at /usr/local/bin"; exit 1; }
grep -q '^ExecStart=/usr/local/bin/dvlcd --config /etc/dvlc/%i.yaml$' "$root/lib/systemd/system/dvlcd@.service" \
  || { echo "dvlcd@.service ExecStart wrong"; exit 1; }
if grep -rq "$dest" "$root/lib/systemd/system"; then echo "DESTDIR leaked into the units"; exit 1; fi
# The installed example configurations validate where they are installed (relative paths hold).
for f in "$root"/share/dvlc/config/robots/*.yaml; do
  "$root/bin/dvlcd" --check-config "$f" > /dev/null 2>&1 || { "$root/bin/dvlcd" --check-config "$f"; exit 1; }
done
echo "install layout ok ($(find "$dest" -type f | wc -l) files)"
if ! command -v systemd-analyze > /dev/null; then
  echo "SKIP systemd-analyze verify: systemd-analyze not installed (package systemd)"
  exit 0
fi
# Verify copies whose ExecStart points into the staged tree (the binaries
# exist there), against the host's own targets. Any message is a failure:
# systemd-analyze exits 0 on "ignoring" warnings.
check="$dest/verify"
mkdir -p "$check"
for u in dvlcd.service dvlcd@.service dvlc-world.service; do
  sed "s#/usr/local/bin/#$root/bin/#" "$root/lib/systemd/system/$u" > "$check/$u"
done
cp "$check/dvlcd@.service" "$check/dvlcd@drone0_sim.service"
cd "$check"
out=$(systemd-analyze verify --man=no ./dvlcd.service ./dvlcd@drone0_sim.service ./dvlc-world.service 2>&1) || {
  echo "systemd-analyze verify failed:"; echo "$out"; exit 1; }
if [ -n "$out" ]; then echo "systemd-analyze verify:"; echo "$out"; exit 1; fi
echo "systemd-analyze verify ok (dvlcd.service, dvlcd@drone0_sim.service, dvlc-world.service)"
