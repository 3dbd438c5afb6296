#!/usr/bin/env bash
# scripts/check_packages.sh BUILD_DIR [PACKAGE_LIST]
#
# After a build, checks that every file the build took from the system belongs to a Debian
# package that scripts/setup.sh installs (PACKAGE_LIST, default scripts/packages.txt) or to one
# those packages depend on, so that a clean Debian 12 machine running scripts/setup.sh gets it.
# (libompl-dev's omplConfig.cmake links -lboost_serialization, whose -dev package
# libompl-dev does not depend on; --no-install-recommends kept it out.)
#
# The files, all outside the source tree and BUILD_DIR:
#   headers    every header the compiler read: the dependency files CMake's Makefile generator
#              writes (BUILD_DIR/**/*.o.d, BUILD_DIR/**/compiler_depend.make);
#   cmake      every CMake file configure read (CMAKE_MAKEFILE_DEPENDS in
#              BUILD_DIR/CMakeFiles/Makefile.cmake: omplConfig.cmake, BoostConfig.cmake, ...);
#   libraries  every library on the link lines (BUILD_DIR/**/link.txt): absolute paths, and -lNAME
#              resolved the way the compiler driver resolves it (-L dirs of the line, then
#              `c++ -print-file-name=libNAME.so`, then .a), plus the compiler's implicit libraries
#              and start files (CMAKE_CXX_IMPLICIT_LINK_LIBRARIES), plus every shared object the
#              built executables load (ldd);
#   tools      the compiler, cc1plus, ar, ranlib, ld, make, cmake and pkg-config CMake used, and
#              Graphviz's dot the tests run (DOT_EXECUTABLE, tests/CMakeLists.txt).
# Each file is looked up with one batched `dpkg -S`, under its own name, its realpath and their
# merged-/usr aliases (/lib/x <-> /usr/lib/x, /bin <-> /usr/bin, ...): dpkg records a file under
# the name its package ships it with, which may be either. A symlink such as libfoo.so (owned by
# libfoo-dev) and its target libfoo.so.1 (owned by libfoo1) are both checked: the -dev package is
# the one a fresh machine misses.
#
# The packages a fresh machine has: the dependency closure (Pre-Depends and Depends, recursively,
# taken from the installed packages' dpkg status with dpkg-query; Recommends are not followed,
# since setup.sh installs with --no-install-recommends) of
#   - the packages in PACKAGE_LIST, and
#   - the base system: every installed package marked Essential: yes or Priority: required.
#     Those are what debootstrap installs even for --variant=minbase (it takes Priority: required
#     plus apt), so every Debian 12 machine has them: libc6, libgcc-s1, libstdc++6 (via apt),
#     zlib1g, ...
# For an alternative dependency (a | b) the first alternative that is installed (directly or as a
# provider of a virtual package) is followed, as apt would choose on a fresh machine.
#
# CHECK_PACKAGES_VERBOSE=1 also lists every file with its owner on stderr.
# Exit status 0 with a one-line summary; 1 with one line per file that no package in the closure
# owns, naming its package and the package to add; 2 on usage errors.
set -euo pipefail
export LC_ALL=C

here="$(cd "$(dirname "$0")" && pwd)"
if (($# < 1 || $# > 2)) || [[ ! -f "$1/CMakeCache.txt" ]]; then
  echo "usage: scripts/check_packages.sh BUILD_DIR [PACKAGE_LIST]   (BUILD_DIR: a CMake build)" >&2
  exit 2
fi
build="$(cd "$1" && pwd -P)"
list="${2:-$here/packages.txt}"
[[ -f "$list" ]] || { echo "check_packages: no package list $list" >&2; exit 2; }
list_name="${list#"$(cd "$here/.." && pwd)/"}"
src="$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt")"
src="$(cd "${src:-$here/..}" && pwd -P)"
cache_var() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt" | head -n1; }
cxx="$(cache_var CMAKE_CXX_COMPILER)"
cxx="${cxx:-c++}"

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# --- headers: tokens of the dependency files that are absolute paths (the generator writes
# every file outside the build tree as an absolute path).
find "$build" \( -name '*.o.d' -o -name compiler_depend.make \) -type f -print0 |
  xargs -0 -r cat | tr ' \t\\' '\n\n\n' | sed -n 's/:$//; /^\//p' | sort -u > "$tmp/headers.all"

# --- cmake files configure read.
sed -n '/^set(CMAKE_MAKEFILE_DEPENDS/,/^)/s/^ *"\(\/[^"]*\)"$/\1/p' \
  "$build/CMakeFiles/Makefile.cmake" 2>/dev/null | sort -u > "$tmp/cmake.all" || true

# --- libraries on the link lines.
resolve_lib() { # NAME [LDIR...]: the file -lNAME links, as the driver finds it
  local name="$1" d f
  shift
  for d in "$@"; do
    for f in "$d/lib$name.so" "$d/lib$name.a"; do
      [[ -e "$f" ]] && { echo "$f"; return; }
    done
  done
  for f in "lib$name.so" "lib$name.a"; do
    f="$("$cxx" -print-file-name="$f")"
    [[ "$f" == /* ]] && { echo "$f"; return; }
  done
  echo "UNRESOLVED -l$name"
}
: > "$tmp/libs.all"
while IFS= read -r -d '' linktxt; do
  dir="$(dirname "$(dirname "$(dirname "$linktxt")")")" # BUILD/x/CMakeFiles/t.dir/link.txt -> BUILD/x
  ldirs=()
  read -r -a words <<< "$(tr '\n' ' ' < "$linktxt")"
  for w in "${words[@]}"; do
    [[ "$w" == -L* ]] && ldirs+=("${w#-L}")
  done
  for w in "${words[@]}"; do
    case "$w" in
      -l*) resolve_lib "${w#-l}" "${ldirs[@]}" >> "$tmp/libs.all" ;;
      /*.so | /*.so.* | /*.a | /*.o) echo "$w" >> "$tmp/libs.all" ;;
      *.so | *.so.* | *.a) [[ "$w" != -* && -e "$dir/$w" ]] && realpath -m "$dir/$w" >> "$tmp/libs.all" ;;
    esac
  done
done < <(find "$build" -path '*/CMakeFiles/*' -name link.txt -print0)
# The driver's implicit libraries and start files.
implicit="$(sed -n 's/^set(CMAKE_CXX_IMPLICIT_LINK_LIBRARIES "\(.*\)")$/\1/p' \
  "$build"/CMakeFiles/*/CMakeCXXCompiler.cmake 2>/dev/null | head -n1)"
for name in ${implicit//;/ }; do
  resolve_lib "$name" >> "$tmp/libs.all"
done
for f in Scrt1.o crti.o crtn.o crtbeginS.o crtendS.o; do
  f="$("$cxx" -print-file-name="$f")"
  [[ "$f" == /* ]] && echo "$f" >> "$tmp/libs.all"
done
# Shared objects the built executables load.
while IFS= read -r -d '' exe; do
  [[ "$(head -c4 "$exe" | od -An -c | tr -d ' ')" == 177ELF ]] || continue
  ldd "$exe" 2>/dev/null | awk -v exe="${exe#"$build"/}" '
    /=> not found/ { print "NOTFOUND " $1 " (loaded by " exe ")"; next }
    $2 == "=>" && $3 ~ /^\// { print $3; next }
    $1 ~ /^\// { print $1 }' >> "$tmp/libs.all"
done < <(find "$build" -path '*/CMakeFiles' -prune -o -type f -perm -u+x -print0)
sort -u "$tmp/libs.all" -o "$tmp/libs.all"

# --- tools.
{
  for v in CMAKE_CXX_COMPILER CMAKE_AR CMAKE_RANLIB CMAKE_LINKER CMAKE_MAKE_PROGRAM CMAKE_COMMAND \
    PKG_CONFIG_EXECUTABLE DOT_EXECUTABLE; do
    cache_var "$v"
  done
  "$cxx" -print-prog-name=cc1plus
} | sed -n '/^\//p' | sort -u > "$tmp/tools.all"

# Files outside the source tree and the build tree, each with its kind.
for kind in headers cmake libs tools; do
  grep -v -e '^UNRESOLVED ' -e '^NOTFOUND ' "$tmp/$kind.all" |
    grep -v -F -e "$src/" -e "$build/" | sed "s/^/$kind	/" || true
done > "$tmp/files"
sed -n 's/^\(UNRESOLVED\|NOTFOUND\) //p' "$tmp/libs.all" > "$tmp/unresolved"

# Each file under its name with . and .. removed but symlinks kept (the driver names
# .../gcc/x86_64-linux-gnu/12/../../../x86_64-linux-gnu/libfoo.so), and under its realpath.
cut -f2 "$tmp/files" | tr '\n' '\0' | xargs -0 -r realpath -s -m -- > "$tmp/names"
tr '\n' '\0' < "$tmp/names" | xargs -0 -r realpath -m -- > "$tmp/real"
cut -f1 "$tmp/files" | paste - "$tmp/names" "$tmp/real" | sort -u -t '	' -k2,2 > "$tmp/files2"
# Candidate names per file: both, and their merged-/usr aliases.
usr_alias='
function alias(p) {
  if (p ~ /^\/usr\/(lib|lib32|lib64|libx32|bin|sbin)\//) return substr(p, 5)
  if (p ~ /^\/(lib|lib32|lib64|libx32|bin|sbin)\//) return "/usr" p
  return p
}'
awk -F'\t' "$usr_alias"'{ print $2; print alias($2); print $3; print alias($3) }' "$tmp/files2" |
  sort -u > "$tmp/candidates"
# dpkg -S takes glob patterns: escape the glob characters, so each path matches only itself.
sed 's/[][*?\\]/\\&/g' "$tmp/candidates" | tr '\n' '\0' |
  xargs -0 -r dpkg-query -S 2>/dev/null | grep -v '^diversion ' > "$tmp/owners" || true

# Installed packages: name, essential, priority, provides, pre-depends + depends.
dpkg-query -W -f='${Package}\t${Status}\t${Essential}\t${Priority}\t${Provides}\t${Pre-Depends}, ${Depends}\n' \
  > "$tmp/status"
sed -e 's/#.*//' -e 's/[[:space:]]//g' -e '/^$/d' "$list" > "$tmp/listed"

awk -F'\t' -v list_name="$list_name" -v ufile="$tmp/unresolved" -v verbose="${CHECK_PACKAGES_VERBOSE:-0}" "$usr_alias"'
function clean(d) { # "libfoo:any (>= 1.2) [amd64]" -> "libfoo"
  gsub(/\([^)]*\)|\[[^]]*\]|<[^>]*>/, "", d); gsub(/[ \t]/, "", d); sub(/:.*/, "", d); return d
}
function first_installed(alt,   n, a, i, name) {
  n = split(alt, a, "|")
  for (i = 1; i <= n; i++) {
    name = clean(a[i])
    if (name in inst) return name
    if (name in provider) return provider[name]
  }
  return ""
}
function owners(p,   o) { o = own[p]; if (o == "") o = own[alias(p)]; return o }
function check(o, label,   n, op, i, owner, sugg, key, c, ck, m, cd, k) { # 1 if reported
  if (o == "") return 0
  n = split(o, op, " ")
  for (i = 1; i <= n; i++) { used[op[i]] = 1; if (op[i] in closure) return 0 }
  # Suggest the unversioned package that depends on the owner when there is one
  # (libboost-serialization1.74-dev -> libboost-serialization-dev), as the list does.
  owner = op[1]; sugg = owner; key = owner; gsub(/[0-9.]/, "", key)
  for (c in inst) {
    if (length(c) >= length(owner)) continue
    ck = c; gsub(/[0-9.]/, "", ck); if (ck != key) continue
    m = split(deps[c], cd, ","); for (k = 1; k <= m; k++) if (first_installed(cd[k]) == owner) sugg = c
  }
  print label ": owned by " owner ", which " list_name " does not pull in: add " sugg " to " list_name " (the list scripts/setup.sh installs)"
  bad++; missing[sugg] = 1
  return 1
}
function add(p) { if (p != "" && !(p in closure)) { closure[p] = 1; queue[++qn] = p } }
FILENAME == ARGV[1] {          # dpkg-query -W: installed packages
  if ($2 !~ / ok installed$/) next
  inst[$1] = 1; deps[$1] = $6
  if ($3 == "yes" || $4 == "required") base[$1] = 1
  n = split($5, pv, ","); for (i = 1; i <= n; i++) { v = clean(pv[i]); if (v != "" && !(v in provider)) provider[v] = $1 }
  next
}
FILENAME == ARGV[2] { listed[++nl] = $1; next }
FILENAME == ARGV[3] {          # dpkg -S: "pkg1, pkg2:arch: /path"
  i = index($0, ": /"); if (!i) next
  path = substr($0, i + 2); n = split(substr($0, 1, i - 1), pk, ", ")
  for (j = 1; j <= n; j++) { sub(/:.*/, "", pk[j]); own[path] = own[path] (own[path] == "" ? "" : " ") pk[j] }
  next
}
{ kind[FNR] = $1; file[FNR] = $2; real[FNR] = $3; nf = FNR }   # the files
END {
  bad = 0
  for (i = 1; i <= nl; i++) {
    if (listed[i] in inst) add(listed[i])
    else { print list_name ": " listed[i] " is listed but not installed (run scripts/setup.sh)"; bad++ }
  }
  for (p in base) add(p)
  for (q = 1; q <= qn; q++) {
    n = split(deps[queue[q]], d, ",")
    for (i = 1; i <= n; i++) add(first_installed(d[i]))
  }
  while ((getline line < ufile) > 0) { print "link: " line ": not found on this machine"; bad++ }
  for (f = 1; f <= nf; f++) {
    count[kind[f]]++
    # The owners of the file under the name the build used, and of its realpath.
    o1 = owners(file[f]); o2 = (real[f] == file[f]) ? "" : owners(real[f])
    if (o1 == "" && o2 == "") {
      print file[f] ": not from any Debian package (" kind[f] "): the build must not use it"; bad++
      continue
    }
    # A missing libfoo-dev (owner of libfoo.so) is the one to report, not also libfoo1.
    if (!check(o1, file[f])) check(o2, file[f] " -> " real[f])
    if (verbose) print kind[f] "\t" file[f] "\t" o1 (o2 == "" ? "" : "\t" real[f] "\t" o2) > "/dev/stderr"
  }
  nu = 0; for (p in used) nu++
  nc = 0; for (p in closure) nc++
  if (bad) {
    s = ""; for (p in missing) s = s " " p
    printf "check_packages: FAILED: %d problem(s)%s\n", bad, (s == "" ? "" : "; add to " list_name ":" s)
    exit 1
  }
  printf "check_packages: OK: %d headers, %d libraries, %d cmake files, %d tools from %d packages, all within the %d-package closure of %s (%d listed) and the base system\n", \
    count["headers"], count["libs"], count["cmake"], count["tools"], nu, nc, list_name, nl
}' "$tmp/status" "$tmp/listed" "$tmp/owners" "$tmp/files2"
