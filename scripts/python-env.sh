#!/usr/bin/env bash
# Create (once) and keep up to date the project-local Python environment <repo>/.venv.
#
#   bash scripts/python-env.sh        # create/update, then exit
#   source scripts/python-env.sh      # same, and export PROJECT_VENV / PROJECT_PYTHON
#
# Afterwards use <repo>/.venv/bin/python. The venv is rebuilt only when it is missing or broken,
# and requirements.txt is re-installed only when its content (or the interpreter) changed: a hash
# stamp is kept in .venv/.requirements.stamp. The fast path prints nothing.
#
# Interpreter choice: $PYTHON if set, else python3.11, else python3 if it is 3.11, else python3 if
# it is newer than 3.11 (with a note on stderr).

_pyenv_main() {
    local script_dir repo venv req stamp_file py want have
    script_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)" || return 1
    repo="$(cd "$script_dir/.." && pwd)" || return 1
    venv="$repo/.venv"
    req="$repo/requirements.txt"
    stamp_file="$venv/.requirements.stamp"

    _pyenv_err() { printf 'python-env: error: %s\n' "$*" >&2; }
    _pyenv_note() { printf 'python-env: %s\n' "$*" >&2; }

    if [ ! -f "$req" ]; then
        _pyenv_err "requirements file not found: $req"
        return 1
    fi

    # --- pick the interpreter -------------------------------------------------------------
    py=""
    if [ -n "${PYTHON:-}" ]; then
        if ! command -v "$PYTHON" >/dev/null 2>&1; then
            _pyenv_err "PYTHON=$PYTHON is not an executable command"
            return 1
        fi
        py="$PYTHON"
    elif command -v python3.11 >/dev/null 2>&1 && python3.11 -c 'import sys' >/dev/null 2>&1; then
        py="python3.11"
    elif command -v python3 >/dev/null 2>&1; then
        local ver
        ver="$(python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null)" || ver=""
        case "$ver" in
            3.11) py="python3" ;;
            3.1[2-9]|3.[2-9][0-9])
                py="python3"
                _pyenv_note "python3.11 not found; using python3 ($ver). The pins in requirements.txt are checked on 3.11." ;;
            "")
                _pyenv_err "python3 is on PATH but does not run"
                return 1 ;;
            *)
                _pyenv_err "python3 is $ver; Python 3.11 is required (Debian/Ubuntu: apt-get install -y python3.11 python3.11-venv)"
                return 1 ;;
        esac
    else
        _pyenv_err "no python3 found on PATH; install Python 3.11 (Debian/Ubuntu: apt-get install -y python3 python3-venv)"
        return 1
    fi

    # What the stamp must say for the venv to be current: requirements content + interpreter version.
    local req_hash py_id
    req_hash="$(sha256sum "$req" | cut -d' ' -f1)" || { _pyenv_err "sha256sum failed"; return 1; }
    py_id="$("$py" -c 'import sys; print("%d.%d.%d" % sys.version_info[:3])' 2>/dev/null)" || {
        _pyenv_err "$py does not run"; return 1; }
    want="$req_hash python-$py_id"

    # --- fast path: nothing to do -----------------------------------------------------------
    if [ -x "$venv/bin/python" ] && [ -f "$stamp_file" ] \
        && [ "$(cat "$stamp_file" 2>/dev/null)" = "$want" ] \
        && "$venv/bin/python" -c 'import sys' >/dev/null 2>&1; then
        return 0
    fi

    # --- slow path, serialized between concurrent callers --------------------------------------
    local have_lock=0
    if command -v flock >/dev/null 2>&1; then
        # lock on requirements.txt itself (read-only fd): no lock file left in the tree
        exec {_pyenv_lock_fd}<"$req" && flock "$_pyenv_lock_fd" && have_lock=1
    fi
    _pyenv_unlock() {
        if [ "$have_lock" = 1 ]; then exec {_pyenv_lock_fd}>&-; fi
    }

    # Another caller may have finished the work while we waited for the lock.
    if [ -x "$venv/bin/python" ] && [ -f "$stamp_file" ] \
        && [ "$(cat "$stamp_file" 2>/dev/null)" = "$want" ]; then
        _pyenv_unlock
        return 0
    fi

    # A venv built by another interpreter version (or a broken one) is rebuilt from scratch.
    if [ -e "$venv" ]; then
        have="$("$venv/bin/python" -c 'import sys; print("%d.%d.%d" % sys.version_info[:3])' 2>/dev/null)" || have=""
        if [ "$have" != "$py_id" ] || ! "$venv/bin/python" -m pip --version >/dev/null 2>&1; then
            _pyenv_note "rebuilding $venv (found python '${have:-none}', want $py_id)"
            rm -rf "$venv"
        fi
    fi

    if [ ! -x "$venv/bin/python" ]; then
        _pyenv_note "creating $venv with $py ($py_id)"
        local venv_log
        venv_log="$(mktemp)"
        if ! "$py" -m venv "$venv" >"$venv_log" 2>&1; then
            rm -rf "$venv"
            local pyver
            pyver="$("$py" -c 'import sys; print("%d.%d" % sys.version_info[:2])')"
            if grep -qiE 'ensurepip|python3(\.[0-9]+)?-venv' "$venv_log"; then
                if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
                    _pyenv_note "venv needs ensurepip; installing python3-venv / python$pyver-venv with apt-get"
                    if ! { apt-get install -y "python$pyver-venv" >/dev/null 2>&1 \
                           || apt-get install -y python3-venv >/dev/null 2>&1 \
                           || { apt-get update >/dev/null 2>&1 \
                                && { apt-get install -y "python$pyver-venv" >/dev/null 2>&1 \
                                     || apt-get install -y python3-venv >/dev/null 2>&1; }; }; }; then
                        _pyenv_err "apt-get could not install python$pyver-venv or python3-venv"
                        cat "$venv_log" >&2; rm -f "$venv_log"; _pyenv_unlock; return 1
                    fi
                    if ! "$py" -m venv "$venv" >"$venv_log" 2>&1; then
                        rm -rf "$venv"
                        _pyenv_err "'$py -m venv' still fails after installing the venv package:"
                        cat "$venv_log" >&2; rm -f "$venv_log"; _pyenv_unlock; return 1
                    fi
                else
                    _pyenv_err "'$py -m venv' failed: ensurepip is missing. Install the venv package," \
                        "e.g. (as root) 'apt-get install -y python$pyver-venv' or 'apt-get install -y python3-venv', then re-run."
                    cat "$venv_log" >&2; rm -f "$venv_log"; _pyenv_unlock; return 1
                fi
            else
                _pyenv_err "'$py -m venv $venv' failed:"
                cat "$venv_log" >&2; rm -f "$venv_log"; _pyenv_unlock; return 1
            fi
        fi
        rm -f "$venv_log"
    fi

    _pyenv_note "installing requirements.txt into $venv"
    local pip_log
    pip_log="$(mktemp)"
    rm -f "$stamp_file"
    if ! PIP_DISABLE_PIP_VERSION_CHECK=1 "$venv/bin/python" -m pip install -q -r "$req" >"$pip_log" 2>&1; then
        _pyenv_err "pip install -r requirements.txt failed:"
        cat "$pip_log" >&2; rm -f "$pip_log"; _pyenv_unlock; return 1
    fi
    rm -f "$pip_log"
    printf '%s\n' "$want" >"$stamp_file"
    _pyenv_note "ready: $venv/bin/python"
    _pyenv_unlock
    return 0
}

if [ "${BASH_SOURCE[0]}" != "$0" ]; then
    # sourced: never exit the caller's shell, leave no shell options changed
    if _pyenv_main; then
        PROJECT_VENV="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/.venv"
        PROJECT_PYTHON="$PROJECT_VENV/bin/python"
        export PROJECT_VENV PROJECT_PYTHON
        unset -f _pyenv_main _pyenv_err _pyenv_note _pyenv_unlock
    else
        unset -f _pyenv_main _pyenv_err _pyenv_note _pyenv_unlock
        return 1
    fi
else
    _pyenv_main
    exit $?
fi
