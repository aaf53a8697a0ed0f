#!/usr/bin/env bash
# Installs the program (PREFIX/bin/evovox) and, when built, the Python module (PREFIX/lib/python3.X/
# site-packages) of a build, so that `evovox` is called by name and `import evovox` works.
#   scripts/install.sh BUILD_DIR [PREFIX]     (PREFIX default: ~/.local, this user's, root's too)
set -euo pipefail
build="$1"
prefix="${2:-$HOME/.local}"
cmake --install "$build" --prefix "$prefix" > /dev/null
# The module's folder under ~/.local is the user site-packages of /usr/bin/python3, found without
# PYTHONPATH: import the installed copy from outside the tree.
if [ "$prefix" = "$HOME/.local" ] && compgen -G "$build/python/evovox*.so" > /dev/null; then
  (cd / && /usr/bin/python3 -c "import evovox")
fi
case ":$PATH:" in
  *":$prefix/bin:"*) ;;
  *) echo "evovox is installed as $prefix/bin/evovox, which is not on PATH: add it with" \
          "export PATH=\"$prefix/bin:\$PATH\" (in ~/.profile or ~/.bashrc for every shell)" ;;
esac
