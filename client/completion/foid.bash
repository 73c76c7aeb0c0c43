# bash completion for foid (installed as share/bash-completion/completions/foid).
# Completes the command, its options (and the global ones, which go before or after it),
# the values of --format, --kind, --status, and file names where a file is expected.
# tests/client/completion_test.cc checks it against `foid --help`.

_foid_command_options() {
  case "$1" in
    model)  echo "" ;;
    run)    echo "--data-out --data --columns" ;;
    advise) echo "" ;;
    submit) echo "--data --columns --wait --max-wait --request-id --daemon --spread" ;;
    wait)   echo "--max-wait" ;;
    status|result|cancel|health) echo "" ;;
    list)   echo "--kind --status --limit --offset --parts" ;;
    query)  echo "--kind --status --limit --offset --parts --where --objective --results" ;;
    export) echo "--format --out" ;;
    prune)  echo "--older-than --state --kind --yes --daemon" ;;
    backup) echo "--daemon" ;;
    plot)   echo "--what --out --parameters --bound" ;;
    report) echo "--out" ;;
    realize) echo "--type --amplitude --offset --period --lead-in --seed --fill --bound --out" ;;
    security) echo "--role" ;;
    campaign) echo "--out --columns --request-id --max-wait" ;;
  esac
}

_foid() {
  local cur prev words cword
  cur="${COMP_WORDS[COMP_CWORD]}"
  prev=""
  ((COMP_CWORD > 0)) && prev="${COMP_WORDS[COMP_CWORD - 1]}"
  local commands="model run advise submit status wait result cancel list query health prune backup export plot report realize campaign security help"
  local global="--json --domain --timeout --security --help --version"

  case "$prev" in
    --format) COMPREPLY=($(compgen -W "csv json mat" -- "$cur")); return 0 ;;
    --what) COMPREPLY=($(compgen -W "spectrum signal ellipses mape power bode step" -- "$cur")); return 0 ;;
    --kind) COMPREPLY=($(compgen -W "simulate identify design experiment advise campaign" -- "$cur")); return 0 ;;
    --status) COMPREPLY=($(compgen -W "queued running done failed cancelled" -- "$cur")); return 0 ;;
    --state) COMPREPLY=($(compgen -W "done failed cancelled" -- "$cur")); return 0 ;;
    --objective) COMPREPLY=($(compgen -W "min-power A D E" -- "$cur")); return 0 ;;
    --role) COMPREPLY=($(compgen -W "submitter viewer" -- "$cur")); return 0 ;;
    --type) COMPREPLY=($(compgen -W "multisine binary gaussian" -- "$cur")); return 0 ;;
    --out|--data|--data-out) COMPREPLY=($(compgen -f -- "$cur")); return 0 ;;
    --security) COMPREPLY=($(compgen -d -- "$cur")); return 0 ;;
    --domain|--timeout|--older-than|--max-wait|--request-id|--daemon|--limit|--offset|--where|--parameters|--bound|--columns|--amplitude|--period|--lead-in|--seed) return 0 ;;
  esac

  # The command is the first word that is not an option or an option's value.
  local command="" i word
  for ((i = 1; i < COMP_CWORD; i++)); do
    word="${COMP_WORDS[i]}"
    case "$word" in
      --domain|--timeout|--security) ((i++)) ;;
      -*) ;;
      *) command="$word"; break ;;
    esac
  done

  if [[ -z "$command" ]]; then
    if [[ "$cur" == -* ]]; then
      COMPREPLY=($(compgen -W "$global" -- "$cur"))
    else
      COMPREPLY=($(compgen -W "$commands" -- "$cur"))
    fi
    return 0
  fi
  if [[ "$command" == help ]]; then
    COMPREPLY=($(compgen -W "$commands" -- "$cur"))
    return 0
  fi
  if [[ "$cur" == -* ]]; then
    COMPREPLY=($(compgen -W "$(_foid_command_options "$command") $global" -- "$cur"))
  elif [[ "$command" == campaign && "$prev" == campaign ]]; then
    # foid campaign start SPEC | add CAMPAIGN DATA.csv | show CAMPAIGN
    COMPREPLY=($(compgen -W "start add show" -- "$cur"))
  elif [[ "$command" == campaign ]]; then
    COMPREPLY=($(compgen -f -- "$cur"))
  elif [[ "$command" == security ]]; then
    # foid security init|add-client|revoke DIR [NAME]: the action, then the project folder.
    if [[ "$prev" == security ]]; then
      COMPREPLY=($(compgen -W "init add-client revoke" -- "$cur"))
    else
      COMPREPLY=($(compgen -d -- "$cur"))
    fi
  else
    case "$command" in
      model|run|advise|submit|export|plot|report|realize) COMPREPLY=($(compgen -f -- "$cur")) ;;
    esac
  fi
  return 0
}

complete -F _foid foid
