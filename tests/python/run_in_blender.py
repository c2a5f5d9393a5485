"""Runs blender_check.py in Debian's Blender, headless; skipped (exit 77) with a message where no
blender is installed (cmake/setup-debian.sh installs it)."""
import os
import shutil
import subprocess
import sys

blender = shutil.which("blender")
if blender is None:
    print("blender is not installed: the Blender test is skipped (apt-get install blender)")
    sys.exit(77)
check = os.path.join(os.path.dirname(os.path.abspath(__file__)), "blender_check.py")
sys.exit(subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1",
                         "--python", check]).returncode)
