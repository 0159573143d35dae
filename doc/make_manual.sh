#!/usr/bin/env bash
# Builds the manual into doc/html with Debian's doxygen, fails on any doxygen warning, and
# copies the parts of Debian's MathJax (libjs-mathjax) the pages load into doc/html/mathjax,
# so that the manual, formulas included, reads offline.
#   bash doc/make_manual.sh [OUTDIR]   (default OUTDIR: doc; installs doxygen and libjs-mathjax if missing)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
missing=()
for p in doxygen libjs-mathjax; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
outdir="$(mkdir -p "${1:-$root/doc}" && cd "${1:-$root/doc}" && pwd)"
cd "$root"
rm -rf "$outdir/html"
# the Doxyfile with the output folder and the warning log in OUTDIR
{ cat doc/Doxyfile; echo "OUTPUT_DIRECTORY = $outdir"; echo "WARN_LOGFILE = $outdir/doxygen_warnings.txt"; } | doxygen -
if [ -s "$outdir/doxygen_warnings.txt" ]; then
  cat "$outdir/doxygen_warnings.txt" >&2
  echo "doxygen warnings: see above" >&2
  exit 1
fi
# doxygen's pages load MathJax.js with the TeX input and the HTML-CSS output (TeX fonts)
mj=/usr/share/javascript/mathjax
out="$outdir/html/mathjax"
mkdir -p "$out/config" "$out/jax/input" "$out/jax/output/HTML-CSS/fonts" "$out/fonts/HTML-CSS"
cp -L "$mj/MathJax.js" "$out/"
cp -rL "$mj/config/TeX-AMS_HTML.js" "$mj/config/TeX-AMS_CHTML.js" "$out/config/"
cp -rL "$mj/extensions" "$mj/localization" "$out/"
cp -rL "$mj/jax/element" "$out/jax/"
cp -rL "$mj/jax/input/TeX" "$out/jax/input/"
for f in "$mj"/jax/output/HTML-CSS/*; do
  [ "$(basename "$f")" = fonts ] || cp -rL "$f" "$out/jax/output/HTML-CSS/"
done
cp -rL "$mj/jax/output/HTML-CSS/fonts/TeX" "$out/jax/output/HTML-CSS/fonts/"
cp -rL "$mj/fonts/HTML-CSS/TeX" "$out/fonts/HTML-CSS/"
# every file the pages name must be there
for f in "$out/MathJax.js" "$out/extensions/tex2jax.js" "$out/jax/input/TeX/config.js" "$out/jax/output/HTML-CSS/config.js"; do
  [ -f "$f" ] || { echo "missing $f" >&2; exit 1; }
done
grep -q 'src="mathjax/MathJax.js"' "$outdir/html/PkgSurfaceMeshPatchLayout.html" \
  || { echo "the pages do not load the manual's own MathJax" >&2; exit 1; }
echo "manual in $outdir/html/index.html"
