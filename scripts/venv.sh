# Sourced by main.sh and test.sh: a Python venv with the importers (PyPI), created if missing,
# and the one system library an importer needs (Ecos, ecospy: Debian's libtbb12), so that the
# README's examples run after either set-up command.
if ! python3 -c "import venv, ensurepip" >/dev/null 2>&1; then
    apt-get update -qq && apt-get install -y -qq python3-venv >/dev/null
fi
if ! ls /usr/lib/x86_64-linux-gnu/libtbb.so.12* >/dev/null 2>&1; then
    apt-get update -qq && apt-get install -y -qq libtbb12 >/dev/null
fi
if [ ! -x venv/bin/python ]; then
    python3 -m venv venv
fi
venv/bin/pip install -q --disable-pip-version-check -r tests/python/requirements.txt
export PATH="$PWD/venv/bin:$PATH"
