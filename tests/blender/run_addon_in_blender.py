"""Runs a model with the built morphomap into a temporary folder, then addon_check.py in Debian's
Blender, headless, on that run and the add-on's zip; skipped (exit 77) with a message where no
blender is installed (cmake/setup-debian.sh installs it).

    run_addon_in_blender.py MORPHOMAP ZIP MODEL

Blender's user folders are pointed into the temporary folder (BLENDER_USER_SCRIPTS, _CONFIG,
_DATAFILES), so installing the add-on touches nothing in the real home."""
import os
import shutil
import subprocess
import sys
import tempfile

morphomap, zip_path, model = sys.argv[1:4]
blender = shutil.which("blender")
if blender is None:
    print("blender is not installed: the add-on's test in Blender is skipped "
          "(apt-get install blender)")
    sys.exit(77)
check = os.path.join(os.path.dirname(os.path.abspath(__file__)), "addon_check.py")
with tempfile.TemporaryDirectory(prefix="morphomap-blender-") as scratch:
    run_dir = os.path.join(scratch, "run")
    subprocess.run([morphomap, "run", model, "--out", run_dir, "--quiet"], check=True)
    env = dict(os.environ)
    for folder in ("SCRIPTS", "CONFIG", "DATAFILES"):
        env["BLENDER_USER_" + folder] = os.path.join(scratch, "user", folder.lower())
    sys.exit(subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1",
                             "--python", check, "--", zip_path, run_dir, scratch],
                            env=env).returncode)
