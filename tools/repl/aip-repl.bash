# bash completion for aip-repl, aip's interactive shell              -*- shell-script -*-
# Installed as share/bash-completion/completions/aip-repl. Completes its options and their
# values (folders for -I); the commands inside the shell complete there, with Tab.
_aip_repl() {
    local cur prev
    cur=${COMP_WORDS[COMP_CWORD]}
    prev=${COMP_WORDS[COMP_CWORD - 1]}
    case $prev in
        -I | --include) COMPREPLY=($(compgen -d -- "$cur")); return ;;
        --max-nodes | --timeout | --max-input-bytes | --max-network-nodes | --max-steps | --max-declarations | \
        --max-files | --max-ancestors) return ;;
    esac
    COMPREPLY=($(compgen -W '-h --help --max-nodes --timeout --max-input-bytes --max-network-nodes --max-steps
        --max-declarations --max-files --max-ancestors --no-history -I --include --version' -- "$cur"))
}
complete -o filenames -F _aip_repl aip-repl
