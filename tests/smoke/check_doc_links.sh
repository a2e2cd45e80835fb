#!/usr/bin/env bash
# Every relative link in the project's Markdown points at something that exists: README.md and docs/*.md, links
# `[text](path)`, images `![alt](path)` and reference definitions `[name]: path`, a `#section` part checked against
# the headings of the file it names (GitHub's anchors: lower case, punctuation dropped, spaces as hyphens, a repeated
# heading numbered -1, -2, ...). Code blocks and `code spans` are not links; http(s):, mailto: and other schemes are
# not checked (no network in a test).
#
#   check_doc_links.sh SOURCE_DIR [FILE.md ...]   checks README.md and docs/*.md of SOURCE_DIR (or the files given,
#                                                 relative to it); prints one line per broken link, exit 1 if any
#   check_doc_links.sh --self-test                checks the checker on a scratch tree of good and broken links
set -euo pipefail
export LC_ALL=C.UTF-8

# The file's text without fenced code blocks and code spans, so `[a](b)` written as code is not taken for a link.
prose() {
  # shellcheck disable=SC2016 # the backticks are Markdown's, not a command substitution
  awk '/^[[:space:]]*(```|~~~)/ { fenced = !fenced; next } !fenced { print }' "$1" | sed 's/`[^`]*`//g'
}

# The anchors of a Markdown file's headings, one per line, as GitHub makes them.
anchors() {
  prose "$1" | sed -n 's/^#\{1,6\}[[:space:]]\{1,\}//p' | sed -E 's/[[:space:]]+#+[[:space:]]*$//' |
    sed -E 's/!?\[([^]]*)\]\([^)]*\)/\1/g' | tr '[:upper:]' '[:lower:]' | sed -E 's/[^[:alnum:] _-]//g; s/ /-/g' |
    awk '{ n = seen[$0]++; print (n ? $0 "-" n : $0) }'
}

# The link targets of a Markdown file, one per line: inline links and images, then reference definitions.
targets() {
  prose "$1" | grep -o '\](<\?[^)[:space:]>]*>\?[^)]*)' | sed -E 's/^\]\(<?//; s/>?([[:space:]]+"[^"]*")?\)$//' || true
  prose "$1" | sed -n -E 's/^ {0,3}\[[^]]+\]:[[:space:]]+<?([^[:space:]>]+)>?.*$/\1/p' || true
}

declare -A anchor_cache  # file -> its anchors, each file's headings read once

# Checks one file; prints "FILE: broken link TARGET (why)" for each broken one; returns the number found (capped).
check_file() {
  local root=$1 file=$2 broken=0 target path anchor dir resolved
  dir=$(dirname "$root/$file")
  while IFS= read -r target; do
    [[ -z "$target" ]] && continue
    [[ "$target" =~ ^[A-Za-z][A-Za-z0-9+.-]*: ]] && continue  # http:, https:, mailto:, ...
    path=${target%%#*}
    anchor=""
    [[ "$target" == *"#"* ]] && anchor=${target#*#}
    if [[ -z "$path" ]]; then
      resolved="$root/$file"
    elif [[ "$path" == /* ]]; then
      resolved="$root$path"  # GitHub reads a leading / as the repository's root
    else
      resolved="$dir/$path"
    fi
    if [[ ! -e "$resolved" ]]; then
      echo "$file: broken link $target (no file ${resolved#"$root"/})"
      broken=$((broken + 1))
      continue
    fi
    if [[ -n "$anchor" && "$resolved" == *.md && -f "$resolved" ]]; then
      [[ -v "anchor_cache[$resolved]" ]] || anchor_cache[$resolved]=$(anchors "$resolved")
      if ! grep -qxF -- "$anchor" <<<"${anchor_cache[$resolved]}"; then
        echo "$file: broken link $target (no heading with anchor #$anchor in ${resolved#"$root"/})"
        broken=$((broken + 1))
      fi
    fi
  done < <(targets "$root/$file")
  return $((broken > 100 ? 100 : broken))
}

check_tree() {
  local root=$1
  shift
  local files=("$@") total=0 file status
  anchor_cache=()
  if [[ ${#files[@]} -eq 0 ]]; then
    files=(README.md)
    for file in "$root"/docs/*.md; do files+=("docs/$(basename "$file")"); done
  fi
  for file in "${files[@]}"; do
    if [[ ! -f "$root/$file" ]]; then
      echo "$file: no such file to check"
      total=$((total + 1))
      continue
    fi
    status=0
    check_file "$root" "$file" || status=$?
    total=$((total + status))
  done
  echo "check_doc_links: ${#files[@]} files, $total broken links"
  [[ $total -eq 0 ]]
}

# A scratch tree whose broken links are known: the checker must name exactly those, and pass once they are fixed.
self_test() {
  local tree out expected
  tree=$(mktemp -d)
  trap 'rm -rf "$tree"' RETURN
  mkdir -p "$tree/docs/images"
  : >"$tree/docs/images/a.png"
  cat >"$tree/README.md" <<'EOF'
# Title

## Set-up: two commands

## Tests

## Tests

See [the guide](docs/guide.md), [its part](docs/guide.md#the-arena-θ-l), [set-up](#set-up-two-commands),
[the second Tests](#tests-1), ![pic](docs/images/a.png), [web](https://example.org/missing) and `[code](nowhere.md)`.
Broken: [gone](docs/gone.md), [bad anchor](docs/guide.md#no-such-part), [own](#nothing-here).

[ref]: docs/also-gone.md

```sh
[fenced](not-a-link.md)
```
EOF
  cat >"$tree/docs/guide.md" <<'EOF'
# Guide

## The arena (θ, L)

Back to [the read-me](../README.md#tests) and [a missing picture](images/b.png).
EOF
  expected="README.md: broken link docs/gone.md (no file docs/gone.md)
README.md: broken link docs/guide.md#no-such-part (no heading with anchor #no-such-part in docs/guide.md)
README.md: broken link #nothing-here (no heading with anchor #nothing-here in README.md)
README.md: broken link docs/also-gone.md (no file docs/also-gone.md)
docs/guide.md: broken link images/b.png (no file docs/images/b.png)
check_doc_links: 2 files, 5 broken links"
  if out=$(check_tree "$tree"); then
    echo "self-test: the checker passed a tree with 5 broken links"
    return 1
  fi
  if [[ "$out" != "$expected" ]]; then
    printf 'self-test: expected\n%s\ngot\n%s\n' "$expected" "$out"
    return 1
  fi
  : >"$tree/docs/gone.md" && : >"$tree/docs/also-gone.md" && : >"$tree/docs/images/b.png"
  sed -i 's/#no-such-part/#guide/; s/#nothing-here/#title/' "$tree/README.md"
  if ! out=$(check_tree "$tree"); then
    printf 'self-test: the fixed tree still fails:\n%s\n' "$out"
    return 1
  fi
  echo "self-test: passed"
}

if [[ $# -ge 1 && "$1" == "--self-test" ]]; then
  self_test
else
  [[ $# -ge 1 ]] || { echo "usage: $0 SOURCE_DIR [FILE.md ...] | --self-test" >&2; exit 2; }
  check_tree "$@"
fi
