#!/bin/sh
# The layers of docs/ARCHITECTURE.md, checked on the sources and on CMake's own link information:
# the project headers each part's sources include, and what each library links, directly or
# through the project's other libraries. Arguments: the source directory, the links file the
# build wrote (one line per library: "name: its LINK_LIBRARIES and INTERFACE_LINK_LIBRARIES").
set -u
src="$1"
links="$2"
report=$(mktemp)
trap 'rm -f "$report"' EXIT

[ -s "$links" ] || { echo "FAIL no link information in $links"; exit 1; }

# includes DIRS ALLOWED: every project header ("atc/...") included under DIRS starts with one of
# the ALLOWED prefixes (space separated).
includes() {
  for dir in $1; do
    [ -d "$src/$dir" ] || { echo "FAIL no directory $dir"; continue; }
    grep -rnoE '#include "atc/[^"]+"' "$src/$dir" --include='*.cpp' --include='*.hpp' |
      while IFS= read -r hit; do
        header=${hit#*#include \"}
        header=${header%\"}
        ok=no
        for prefix in $2; do
          case "$header" in "$prefix"*) ok=yes ;; esac
        done
        [ "$ok" = yes ] || echo "FAIL ${hit#"$src/"}: $dir includes only $2"
      done
  done
}

# The names LIBRARY links, directly or through the project's libraries of the links file.
linked() {
  awk -v start="$1" '
    { name = $1; sub(":$", "", name); line = $0; sub("^[^:]*:", "", line)
      gsub(/\$<[A-Z_]+:/, " ", line); gsub(/[>;,]/, " ", line); deps[name] = line }
    END {
      todo[start] = 1
      for (more = 1; more;) {
        more = 0
        for (t in todo) {
          delete todo[t]
          if (t in seen) continue
          seen[t] = 1
          if (!(t in deps)) continue
          k = split(deps[t], d, " ")
          for (i = 1; i <= k; i++) {
            x = d[i]; sub("::@.*", "", x)
            if (x != "" && !(x in seen)) { out[x] = 1; todo[x] = 1; more = 1 }
          }
        }
      }
      for (x in out) print x
    }' "$links"
}

# generated_nowhere DIRS: no source under DIRS includes the generated types ("atm.h",
# "atmPubSubTypes.h"): atm_dds converts the plain ICD types, one converter per topic.
generated_nowhere() {
  for dir in $1; do
    grep -rnoE '#include "atm(PubSubTypes)?\.h"' "$src/$dir" --include='*.cpp' --include='*.hpp' |
      while IFS= read -r hit; do echo "FAIL ${hit#"$src/"}: only idl/src/ sees the generated types"; done
  done
}

# own_headers_only DIRS: a library's sources under DIRS include, besides "atc/..." headers, only
# private headers beside them in their own folder (and idl/src/ the generated types): never a
# program's header.
own_headers_only() {
  for dir in $1; do
    grep -rnoE '#include "[^"]+"' "$src/$dir" --include='*.cpp' --include='*.hpp' |
      while IFS= read -r hit; do
        file=${hit%%:*}
        header=${hit#*#include \"}
        header=${header%\"}
        case "$header" in atc/*) continue ;; esac
        case "$file:$header" in "$src"/idl/src/*:atm.h | "$src"/idl/src/*:atmPubSubTypes.h) continue ;; esac
        [ -f "$(dirname "$file")/$header" ] ||
          echo "FAIL ${hit#"$src/"}: a library includes only atc/ headers and its own private ones"
      done
  done
}

# links_none LIBRARY FORBIDDEN: LIBRARY links none of the FORBIDDEN names (space separated).
links_none() {
  grep -q "^$1:" "$links" || { echo "FAIL $1 is not in $links"; return; }
  all=$(linked "$1")
  for f in $2; do
    if echo "$all" | grep -qE "(^|/)(lib)?$f([.:]|$)"; then
      echo "FAIL $1 links $f (it links $(echo "$all" | tr '\n' ' '))"
    fi
  done
}

# The rules, a table that grows with each library and each move.
fastdds="fastrtps fastcdr atm_dds atm_idl"
{
  includes "common" "atc/common/"
  includes "idl/icd" "atc/icd/"
  includes "simulator/include simulator/src" "atc/simulator/ atc/icd/ atc/common/"
  includes "trainer/policy" "atc/policy/ atc/simulator/ atc/icd/ atc/common/"
  includes "trainer/include trainer/src" "atc/trainer/ atc/policy/ atc/simulator/ atc/icd/ atc/common/"
  includes "service/src service/include" "atc/service/ atc/policy/ atc/simulator/ atc/icd/ atc/common/"
  includes "service/surveillance" "atc/surveillance/ atc/simulator/ atc/icd/ atc/common/"
  includes "service/record/include service/record/src" "atc/recording/ atc/icd/ atc/common/"
  includes "service/shadow/include service/shadow/src" "atc/shadow/ atc/recording/ atc/simulator/ atc/icd/ atc/common/"
  includes "service" "atc/service/ atc/surveillance/ atc/recording/ atc/shadow/ atc/policy/ atc/simulator/ atc/icd/ atc/common/ atc/dds/ atc/git_revision.hpp"
  generated_nowhere "common idl/icd idl/include simulator trainer service"
  own_headers_only "common idl/icd idl/include idl/src simulator/include simulator/src trainer/policy trainer/include trainer/src service/src service/include service/surveillance service/record/include service/record/src service/shadow/include service/shadow/src"
  links_none atm_common "$fastdds atm_sim atm_policy atm_training atm_service atm_program"
  links_none atm_icd "$fastdds atm_common atm_sim atm_policy atm_training atm_service atm_program"
  links_none atm_program "$fastdds atm_sim atm_policy atm_training atm_service"
  links_none atm_sim "$fastdds atm_policy atm_training atm_service atm_program"
  links_none atm_policy "$fastdds atm_training atm_service atm_program"
  links_none atm_training "$fastdds atm_service atm_program"
  links_none atm_service "$fastdds atm_training atm_program"
  links_none atm_surveillance "$fastdds atm_policy atm_training atm_service atm_program"
  links_none atm_recording "$fastdds atm_sim atm_policy atm_training atm_service atm_program atm_surveillance"
  links_none atm_shadow "$fastdds atm_policy atm_training atm_service atm_program atm_surveillance"
} > "$report"
cat "$report"
if grep -q '^FAIL' "$report"; then exit 1; fi
echo "ok: the layers hold"
