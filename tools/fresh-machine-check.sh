#!/usr/bin/env bash
# Proves that a clone of this repository alone works on a fresh Debian 12 machine, the way a newcomer meets it:
# debootstraps a minimal bookworm (--variant=minbase) into a scratch folder, installs git there (the one thing a
# newcomer brings), clones the repository's committed HEAD inside the chroot with nothing beside it, and runs the
# README's two Quick start commands exactly as written, as root. Command 1 must write showcase.png; command 2 must
# run the whole suite green. On failure it prints the failing command's last lines and exits non-zero; the mounts
# are undone and the scratch folder removed on every exit (--keep leaves the folder for a look inside).
#
# It takes about twenty-one minutes and 4.5 GiB of scratch space on two cores (debootstrap, the packages, two builds,
# the suite), so it is not part of .ci/run; run it before saying that a change to the dependencies or the build
# is done.
#
# Usage: tools/fresh-machine-check.sh [--keep] [--dir DIR] [--mirror URL] [--ref REF]
#   --dir DIR     scratch folder (default: a new folder under /var/tmp); must not exist or be empty
#   --mirror URL  Debian mirror for debootstrap (default: http://deb.debian.org/debian)
#   --ref REF     what to check out in the clone (default: HEAD of this repository; uncommitted changes are
#                 not part of a clone, so they are not checked)
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mirror=http://deb.debian.org/debian
scratch=""
keep=0
ref=HEAD
while [ $# -gt 0 ]; do
  case "$1" in
    --keep) keep=1 ;;
    --dir) scratch=$2; shift ;;
    --mirror) mirror=$2; shift ;;
    --ref) ref=$2; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "fresh-machine-check: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

say() { printf 'fresh-machine-check: %s\n' "$*"; }
die() { printf 'fresh-machine-check: %s\n' "$*" >&2; exit 1; }

[ "$(id -u)" -eq 0 ] || die "needs root (debootstrap, chroot and mounts)"
command -v debootstrap >/dev/null || die "needs debootstrap: apt-get install -y debootstrap"
commit=$(git -C "$repo" rev-parse --verify "$ref^{commit}") || die "'$ref' is not a commit of $repo"
if [ -n "$(git -C "$repo" status --porcelain)" ]; then
  say "note: the working tree has uncommitted changes; only $ref ($commit) is checked"
fi

if [ -z "$scratch" ]; then
  scratch=$(mktemp -d /var/tmp/facet-fresh.XXXXXX)
else
  mkdir -p "$scratch"
  [ -z "$(ls -A "$scratch")" ] || die "$scratch is not empty"
fi
chroot_dir="$scratch/bookworm"
mounted=()

cleanup() {
  local status=$?
  # Undo the mounts innermost first; a lazy unmount if something inside is still busy.
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount -R "${mounted[$i]}" 2>/dev/null || umount -R -l "${mounted[$i]}" 2>/dev/null || true
  done
  if [ "$keep" -eq 1 ]; then
    say "kept $scratch"
  elif awk -v d="$chroot_dir/" 'index($2, d) == 1 {found = 1} END {exit !found}' /proc/self/mounts; then
    say "something is still mounted under $chroot_dir; not removing $scratch"
  else
    rm -rf --one-file-system "$scratch"
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

bind() {  # bind <source> <target inside the chroot> [ro]
  mkdir -p "$chroot_dir$2"
  mount --rbind "$1" "$chroot_dir$2"
  mount --make-rslave "$chroot_dir$2"
  mounted+=("$chroot_dir$2")
  if [ "${3:-}" = ro ]; then mount -o remount,bind,ro "$chroot_dir$2"; fi
}

# in_chroot <log> <command>: runs a shell command inside the chroot as a root login would, with a clean
# environment (nothing of this machine's PATH, caches or display leaks in).
in_chroot() {
  local log=$1; shift
  chroot "$chroot_dir" /usr/bin/env -i HOME=/root USER=root LOGNAME=root SHELL=/bin/bash TERM=dumb LANG=C.UTF-8 \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin /bin/bash -c "$*" >"$log" 2>&1
}

step() {  # step <name> <log> <command>: runs it, and on failure prints the log's last lines and stops
  local name=$1 log=$2; shift 2
  local start=$SECONDS
  say "$name ..."
  if in_chroot "$log" "$@"; then
    say "$name: ok ($((SECONDS - start)) s)"
  else
    local rc=$?
    printf '\nfresh-machine-check: FAILED: %s (exit %d after %d s); its last lines:\n' "$name" "$rc" "$((SECONDS - start))" >&2
    tail -n 60 "$log" >&2
    exit 1
  fi
}

logs="$scratch/logs"
mkdir -p "$logs"
say "debootstrap --variant=minbase bookworm into $chroot_dir"
if ! debootstrap --variant=minbase bookworm "$chroot_dir" "$mirror" >"$logs/debootstrap.log" 2>&1; then
  tail -n 30 "$logs/debootstrap.log" >&2
  die "debootstrap failed"
fi
cp /etc/resolv.conf "$chroot_dir/etc/resolv.conf"
mount -t proc proc "$chroot_dir/proc"
mounted+=("$chroot_dir/proc")
bind /dev /dev
# The repository to clone from, read-only: the clone inside gets only what git transports (committed files).
bind "$repo" /srv/origin ro

step "install git (the newcomer's one tool)" "$logs/git.log" \
  "apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q git ca-certificates"
step "git clone" "$logs/clone.log" \
  "git config --global --add safe.directory '*' && git clone -q --no-local /srv/origin /root/facet && cd /root/facet && git checkout -q $commit"
[ ! -e "$chroot_dir/root/shared" ] || die "a folder named shared sits beside the clone"

# The README's Quick start, exactly as written there.
mapfile -t commands < <(awk '/^## Quick start/{q=1; next} q && /^## /{exit} q && /^```sh$/{c=1; next} c && /^```$/{c=0; next} c' "$chroot_dir/root/facet/README.md")
[ "${#commands[@]}" -eq 2 ] || die "expected two commands in the README's Quick start, found ${#commands[@]}"
step "README command 1: ${commands[0]}" "$logs/command1.log" "cd /root/facet && ${commands[0]}"
[ -s "$chroot_dir/root/facet/showcase.png" ] || { tail -n 30 "$logs/command1.log" >&2; die "command 1 wrote no showcase.png"; }
step "README command 2: ${commands[1]}" "$logs/command2.log" "cd /root/facet && ${commands[1]}"

printf '\n--- command 1 (%s), last lines ---\n' "${commands[0]}"
tail -n 8 "$logs/command1.log"
printf '\n--- command 2 (%s), last lines ---\n' "${commands[1]}"
grep -E 'tests passed|tests failed' "$logs/command2.log" || true
tail -n 8 "$logs/command2.log"
say "scratch space used: $(du -sh --one-file-system "$scratch" 2>/dev/null | cut -f1)"
say "PASSED: a clone of $commit alone, on a fresh Debian 12 (minbase), ran both README commands"
