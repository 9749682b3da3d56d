#!/usr/bin/env bash
# Makes `import staralgo` find the module built in DIR (default build/release/python): writes a
# staralgo-build.pth naming DIR into the site-packages of Debian's python3 (as root; else the
# user's site-packages), and of the python3 on PATH when that is another interpreter of the same
# ABI (a pyenv python, say). Idempotent; `rm` the .pth files to undo.
set -euo pipefail
cd "$(dirname "$0")/.."
DIR="$(cd "${1:-build/release/python}" && pwd)"
module=$(ls "$DIR"/staralgo*.so 2>/dev/null | head -1)
[ -n "$module" ] || { echo "register_python: no staralgo module in $DIR" >&2; exit 1; }
tag=$(basename "$module" | cut -d. -f2)   # cpython-311-x86_64-linux-gnu
registered=()
for py in /usr/bin/python3 "$(command -v python3 || true)"; do
  [ -x "$py" ] || continue
  [ "$("$py" -c 'import sysconfig; print(sysconfig.get_config_var("SOABI"))')" = "$tag" ] || continue
  real=$(readlink -f "$(command -v "$py")")
  for r in "${registered[@]:-}"; do [ "$r" = "$real" ] && continue 2; done
  site=$("$py" -c 'import site, os; d = site.getsitepackages()[0]; print(d if os.access(os.path.dirname(d), os.W_OK) else site.getusersitepackages())')
  mkdir -p "$site"
  echo "$DIR" > "$site/staralgo-build.pth"
  registered+=("$real")
  echo "register_python: $py imports staralgo from $DIR ($site/staralgo-build.pth)"
done
