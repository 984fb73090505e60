# bash completion for aipc, the aip compiler                       -*- shell-script -*-
# Installed as share/bash-completion/completions/aipc (bash-completion loads it on first use); or
# source it. Completes commands, options, option values, the problems and agents the .aip files
# on the line declare (and the agents installed with aipc), and files. Works with and without
# the bash-completion package. tests/cli/completion.py checks it against `aipc … --help`.

# The names `KEYWORD NAME` declares at the start of a line of each readable FILE.
_aipc_declared() {
    local keyword=$1 f
    shift
    for f in "$@"; do
        [[ -f $f && -r $f ]] || continue
        sed -n "s/^[[:space:]]*$keyword[[:space:]][[:space:]]*\\([A-Za-z0-9_.-][A-Za-z0-9_.-]*\\).*/\\1/p" -- "$f" 2>/dev/null
    done
}

# The agents aipc ships: share/aip/agents beside the aipc that would run.
_aipc_shipped_agent_files() {
    local exe dir
    exe=$(type -P "${1:-aipc}" 2>/dev/null) || return
    dir=${exe%/*}/../share/aip/agents
    [[ -d $dir ]] && printf '%s\n' "$dir"/*.aip
}

_aipc() {
    local cur prev words cword
    if declare -F _init_completion >/dev/null 2>&1; then
        _init_completion -n = || return
    else
        cur=${COMP_WORDS[COMP_CWORD]}
        prev=${COMP_WORDS[COMP_CWORD - 1]}
        words=("${COMP_WORDS[@]}")
        cword=$COMP_CWORD
    fi
    # `--opt=value` split at '=' by COMP_WORDBREAKS: the option is two words back.
    if [[ $cur == = ]]; then
        cur=
    elif [[ $prev == = && $cword -ge 2 ]]; then
        prev=${words[cword - 2]}
    fi
    if [[ $cur == --*=* ]]; then
        prev=${cur%%=*}
        cur=${cur#*=}
    fi

    local global='--diagnostics --color -o --output --max-nodes --timeout --restarts --restart-cutoff --seed
        --no-nogoods --propagation --max-input-bytes --max-network-nodes --max-files --max-ancestors --max-steps --max-declarations
        -I --include -v --verbose
        -q --quiet -h --help --version --list-targets'
    local commands='check dump temporal plan explain translate agents compile pddl'
    local translation='--problem --method --max-orderings --max-frontier'

    # The command (and subcommand) typed so far, and the files on the line.
    local command= sub= i w files=()
    for ((i = 1; i < cword; i++)); do
        w=${words[i]}
        case $w in
            -o | --output | --diagnostics | --color | --max-nodes | --timeout | --restarts | --restart-cutoff | --seed | --propagation | \
                --max-input-bytes | --max-network-nodes | --max-files | --max-ancestors | --max-steps | --max-declarations | \
                -I | --include | --problem | \
                --method | --max-orderings | --max-frontier | --agent | --target | -O | --option | --speak | --format | \
                --search | --weight | --flaws | --plan)
                ((i++))
                continue
                ;;
            -*) continue ;;
        esac
        if [[ -z $command ]]; then
            command=$w
        elif [[ ($command == temporal || $command == pddl) && -z $sub ]]; then
            sub=$w
        else
            files+=("$w")
        fi
    done

    # The value of an option.
    case $prev in
        --diagnostics) COMPREPLY=($(compgen -W 'text json' -- "$cur")); return ;;
        --color) COMPREPLY=($(compgen -W 'auto always never' -- "$cur")); return ;;
        --restarts) COMPREPLY=($(compgen -W 'none geometric luby' -- "$cur")); return ;;
        --propagation) COMPREPLY=($(compgen -W 'auto full partial' -- "$cur")); return ;;
        --method) COMPREPLY=($(compgen -W 'endpoint closure' -- "$cur")); return ;;
        --search) COMPREPLY=($(compgen -W 'gbfs-ff gbfs-add pocl auto' -- "$cur")); return ;;
        --flaws) COMPREPLY=($(compgen -W 'lcfr mc' -- "$cur")); return ;;
        --format)
            local formats='text json'
            case $command/$sub in
                plan/ | translate/) formats='text json dot' ;;
                temporal/*) formats='input gqr named' ;;
            esac
            COMPREPLY=($(compgen -W "$formats" -- "$cur"))
            return
            ;;
        --target)
            COMPREPLY=($(compgen -W "$("${words[0]}" --list-targets 2>/dev/null | sed -n 's/^\([a-z0-9_-][a-z0-9_-]*\) .*/\1/p')" -- "$cur"))
            return
            ;;
        -O | --option)
            local target= j
            for ((j = 1; j < cword; j++)); do [[ ${words[j]} == --target ]] && target=${words[j + 1]}; done
            COMPREPLY=($(compgen -W "$("${words[0]}" --list-targets 2>/dev/null | awk -v t="$target" '
                /^[^ ]/ { current = $1 } /^  -O / && (t == "" || t == current) { sub(/=.*/, "=", $2); print $2 }')" -- "$cur"))
            [[ ${#COMPREPLY[@]} -eq 1 && ${COMPREPLY[0]} == *= ]] && compopt -o nospace 2>/dev/null
            return
            ;;
        --problem)
            COMPREPLY=($(compgen -W "$(_aipc_declared problem "${files[@]}")" -- "$cur"))
            return
            ;;
        --agent)
            local shipped
            mapfile -t shipped < <(_aipc_shipped_agent_files "${words[0]}")
            COMPREPLY=($(compgen -W "$(_aipc_declared agent "${files[@]}" "${shipped[@]}")" -- "$cur"))
            return
            ;;
        -I | --include)
            COMPREPLY=($(compgen -d -- "$cur"))
            return
            ;;
        -o | --output | --speak | --plan)
            COMPREPLY=($(compgen -f -- "$cur"))
            return
            ;;
        --max-nodes | --timeout | --restart-cutoff | --seed | --max-input-bytes | --max-network-nodes | --max-files | \
            --max-ancestors | --max-steps | --max-declarations | --max-orderings | --max-frontier | --weight)
            return
            ;;
    esac

    local options=
    case $command/$sub in
        /) options=$global ;;
        check/) options='-h --help' ;;
        dump/) options='-h --help --ast --model --format' ;;
        temporal/) options='-h --help' ;;
        temporal/check) options='-h --help --explain --stats' ;;
        temporal/close) options='-h --help --format --explain' ;;
        temporal/solve | temporal/minimal) options='-h --help --format --explain --stats' ;;
        temporal/compose) options='-h --help' ;;
        plan/) options='-h --help --problem --format --trace' ;;
        explain/) options='-h --help --problem' ;;
        translate/) options="-h --help $translation --agent --format" ;;
        agents/) options="-h --help $translation --format" ;;
        compile/) options="-h --help $translation --agent --target -O --option --speak" ;;
        pddl/) options='-h --help' ;;
        pddl/solve) options='-h --help --search --weight --flaws --partial-order --stats' ;;
        pddl/validate) options='-h --help' ;;
        pddl/export) options='-h --help --problem' ;;
        pddl/check) options='-h --help --problem --plan' ;;
    esac
    if [[ $cur == -* ]]; then
        # aipc's own options may also follow a command.
        [[ -n $command ]] && options="$options $global"
        COMPREPLY=($(compgen -W "$options" -- "$cur"))
        return
    fi
    if [[ -z $command ]]; then
        COMPREPLY=($(compgen -W "$commands" -- "$cur"))
        return
    fi
    case $command/$sub in
        temporal/) COMPREPLY=($(compgen -W 'check close solve minimal compose' -- "$cur")); return ;;
        pddl/) COMPREPLY=($(compgen -W 'solve validate export check' -- "$cur")); return ;;
        temporal/compose) return ;;
    esac
    # Operands are files: .aip files for the language commands, any file otherwise.
    case $command/$sub in
        check/ | dump/ | plan/ | explain/ | translate/ | agents/ | compile/ | pddl/export | pddl/check)
            COMPREPLY=($(compgen -f -X '!*.aip' -- "$cur") $(compgen -d -- "$cur"))
            ;;
        *) COMPREPLY=($(compgen -f -- "$cur")) ;;
    esac
}
complete -o filenames -F _aipc aipc
