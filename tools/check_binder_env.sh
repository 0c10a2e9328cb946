#!/usr/bin/env bash
# Prove that binder/ builds a working environment: a fresh virtual environment
# with exactly binder/requirements.txt, then binder/postBuild from the repository
# root (as repo2docker runs it), then the notebooks as tests.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

venv_dir="$(mktemp -d)"
trap 'rm -rf "$venv_dir"' EXIT

python3 -m venv "$venv_dir/venv"
# shellcheck disable=SC1091
source "$venv_dir/venv/bin/activate"
python -m pip install --upgrade pip
python -m pip install -r binder/requirements.txt
binder/postBuild  # run as repo2docker does: needs its executable bit

if compgen -G "notebooks/*.ipynb" > /dev/null; then
    python -m pytest --nbval-lax --nbval-current-env notebooks
else
    echo "check_binder_env: notebooks/ has no notebooks yet; checking only that rowcouple imports."
    # From outside the work tree, so that the installed copy is the one imported.
    (cd "$venv_dir" && python -c "import rowcouple; print('imported', rowcouple.__file__)")
fi
