# Bash completion for aquasim (installed to
# PREFIX/share/bash-completion/completions/aquasim; from a source tree:
# `source scripts/aquasim-completion.bash`). Completes the subcommands (and
# `help CMD`), each
# one's options (tests/cli/test_install.py checks them against --help),
# the experiment keys after --set (from the program's own key reference,
# `aquasim schema --format markdown`, read once a shell), experiment files
# (*.yaml) and results files (*.h5).
_aquasim_keys() {
  if [ -z "${_aquasim_key_list:-}" ]; then
    _aquasim_key_list=$("$1" schema --format markdown 2>/dev/null |
      sed -n 's/^| `\([^`*]*\)`.*/\1/p' | sort -u)
  fi
  printf '%s\n' "$_aquasim_key_list"
}

_aquasim() {
  local cur prev sub options
  cur="${COMP_WORDS[COMP_CWORD]}"
  prev="${COMP_WORDS[COMP_CWORD-1]}"
  sub="${COMP_WORDS[1]:-}"
  if [ "$COMP_CWORD" -eq 1 ]; then
    COMPREPLY=($(compgen -W "run plan validate info merge schema help --help --version" -- "$cur"))
    return
  fi
  if [ "$sub" = "help" ]; then  # aquasim help CMD
    [ "$COMP_CWORD" -eq 2 ] && COMPREPLY=($(compgen -W "run plan validate info merge schema" -- "$cur"))
    return
  fi
  case "$sub" in
    run) options="-h --help -o --output -j --jobs --set --allow-large --allow-long
                  --progress-every --depfile -q --quiet --shard --allow-empty-shard --resume
                  --resume-or-restart
                  --checkpoint-every --no-checkpoint" ;;
    plan) options="-h --help --set --allow-large --allow-long --count" ;;
    validate) options="-h --help --set --allow-large --allow-long" ;;
    info) options="-h --help -e --experiment --verify --runs --metrics-only --exact" ;;
    merge) options="-h --help -o --output -q --quiet" ;;
    schema) options="-h --help -o --output -f --format" ;;
    *) return ;;
  esac
  case "$prev" in
    -o|--output|--depfile) COMPREPLY=($(compgen -f -- "$cur")); return ;;
    -f|--format) COMPREPLY=($(compgen -W "json markdown signals" -- "$cur")); return ;;
    --set)  # KEY=VALUE: the keys, then the value is the user's
      if [[ "$cur" != *=* ]]; then
        COMPREPLY=($(compgen -W "$(_aquasim_keys "${COMP_WORDS[0]}")" -S = -- "$cur"))
        compopt -o nospace 2>/dev/null
      fi
      return ;;
    -j|--jobs|--shard|--progress-every|--checkpoint-every|--runs) return ;;
  esac
  if [[ "$cur" == -* ]]; then
    COMPREPLY=($(compgen -W "$options" -- "$cur"))
  elif [ "$sub" = "info" ] || [ "$sub" = "merge" ]; then
    COMPREPLY=($(compgen -f -X '!*.h5' -- "$cur") $(compgen -d -- "$cur"))
  else
    COMPREPLY=($(compgen -f -X '!*.yaml' -- "$cur") $(compgen -d -- "$cur"))
  fi
}
complete -o filenames -F _aquasim aquasim
