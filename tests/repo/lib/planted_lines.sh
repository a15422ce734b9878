# The self-test the repository checks share (sourced; bash): plants clean and offending
# lines in a scratch checkout and holds the check `check DIR` (exit 0 clean, 1 caught,
# 77 not a checkout's top) to each.
#   planted_lines_self_test NOUN GOOD_ARRAY_NAME BAD_ARRAY_NAME
planted_lines_self_test() {
  local noun=$1
  local -n good_lines=$2 bad_lines=$3
  local tmp rc i report
  tmp=$(mktemp -d) || return 1
  trap 'rm -rf "$tmp"; trap - RETURN' RETURN
  git -C "$tmp" init -q && git -C "$tmp" config user.email t@t && git -C "$tmp" config user.name t
  printf '%s\n' "${good_lines[@]}" >"$tmp/good.txt"
  git -C "$tmp" add good.txt
  check "$tmp" >/dev/null; rc=$?
  [[ $rc -eq 0 ]] || { echo "self-test FAILED: clean lines flagged (exit $rc)"; check "$tmp"; return 1; }
  for i in "${!bad_lines[@]}"; do
    printf '%s\n' "${bad_lines[$i]}" >"$tmp/bad$i.txt"
    git -C "$tmp" add "bad$i.txt"
  done
  report=$(check "$tmp"); rc=$?
  [[ $rc -eq 1 ]] || { echo "self-test FAILED: exit $rc on the planted $noun"; echo "$report"; return 1; }
  for i in "${!bad_lines[@]}"; do
    grep -q "bad$i.txt:1:" <<<"$report" || { echo "self-test FAILED: not caught: ${bad_lines[$i]}"; return 1; }
  done
  rm -rf "$tmp/notgit" && mkdir "$tmp/notgit"
  check "$tmp/notgit" >/dev/null; rc=$?
  [[ $rc -eq 77 ]] || { echo "self-test FAILED: a folder inside a checkout but not its top gave exit $rc, not 77"; return 1; }
  echo "ok: the check catches all ${#bad_lines[@]} planted $noun, passes ${#good_lines[@]} clean lines, skips a non-checkout"
}
