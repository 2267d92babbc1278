#!/usr/bin/env python3
"""The README's commands, run as a user runs them, so the guide cannot rot.

Every command in a ```sh block of README.md is run in order in a fresh folder holding
`build` and `config` (links to the build and the source's config), under the X display
this test is given (ctest runs it under its own Xvfb). A command must exit 0; one that
opens a window (osteon view, studio or run without --screenshot, --headless or
--script; osgviewer) must show a window and keep it open until it is closed here. The
README's set-up commands (./scripts/...) are the CI's own and are left out. Also: the
README stays a guide of at most 500 lines, and every relative link in it and in docs/
names a file that exists.

usage: readme_commands.py SOURCE_DIR BUILD_DIR
"""
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

MAX_README_LINES = 500
WINDOW_SECONDS = 60  # a window must appear within this (a CT is read and meshed first)
COMMAND_SECONDS = 600


def sh_commands(readme_text):
    """Each command of the ```sh blocks: continuation lines joined, here-documents kept whole."""
    commands, block, in_sh = [], [], False
    for line in readme_text.split("\n"):
        if line.startswith("```"):
            if in_sh:
                commands += split_block(block)
            in_sh, block = line.strip() == "```sh", []
        elif in_sh:
            block.append(line)
    return commands


def split_block(lines):
    commands, n = [], 0
    while n < len(lines):
        line = lines[n]
        n += 1
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        text = line
        while text.endswith("\\") and n < len(lines):
            text += "\n" + lines[n]
            n += 1
        heredoc = re.search(r"<<-?'?(\w+)'?", text)
        if heredoc:
            while n < len(lines):
                text += "\n" + lines[n]
                n += 1
                if lines[n - 1].strip() == heredoc.group(1):
                    break
        commands.append(text)
    return commands


def opens_window(command):
    words = command.split("#")[0].split()
    while words and re.match(r"^\w+=", words[0]):
        words = words[1:]
    if not words:
        return False
    if words[0] == "osgviewer":
        return True
    interactive = words[0].endswith("osteon") and any(w in ("view", "studio", "run") for w in words[1:3])
    return interactive and not any(w in ("--screenshot", "--headless", "--script") for w in words)


def visible_windows():
    windows = []
    for by in ("--name", "--class"):  # osgviewer's window has a class and no name
        found = subprocess.run(["xdotool", "search", "--onlyvisible", by, "."], capture_output=True, text=True)
        windows += found.stdout.split()
    return windows


def stop(process):
    os.killpg(process.pid, signal.SIGTERM)
    try:
        process.wait(timeout=10)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()


def run_window_command(command, folder):
    process = subprocess.Popen(["bash", "-c", command], cwd=folder, start_new_session=True,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.monotonic() + WINDOW_SECONDS
    while time.monotonic() < deadline:
        if process.poll() is not None:
            return f"exited ({process.returncode}) instead of keeping its window open:\n{process.stdout.read()}"
        if visible_windows():
            time.sleep(1.0)  # a frame or two drawn with the window up
            if process.poll() is not None:
                return f"closed its window at once (exit {process.returncode}):\n{process.stdout.read()}"
            stop(process)
            return None
        time.sleep(0.25)
    stop(process)
    return f"showed no window within {WINDOW_SECONDS} s"


def run_command(command, folder):
    try:
        done = subprocess.run(["bash", "-c", command], cwd=folder, capture_output=True, text=True,
                              timeout=COMMAND_SECONDS)
    except subprocess.TimeoutExpired:
        return f"took longer than {COMMAND_SECONDS} s"
    if done.returncode != 0:
        return f"exit {done.returncode}:\n{done.stdout[-2000:]}{done.stderr[-2000:]}"
    return None


def broken_links(source):
    broken = []
    pages = [os.path.join(source, "README.md"), os.path.join(source, "ARCHITECTURE.md")]
    for root, _, files in os.walk(os.path.join(source, "docs")):
        pages += [os.path.join(root, f) for f in files if f.endswith(".md")]
    for page in pages:
        text = open(page, encoding="utf-8").read()
        for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text):
            if re.match(r"^[a-z]+:", target):
                continue
            if not os.path.exists(os.path.join(os.path.dirname(page), target)):
                broken.append(f"{os.path.relpath(page, source)}: {target}")
    return broken


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    source, build = map(os.path.abspath, sys.argv[1:])
    readme_text = open(os.path.join(source, "README.md"), encoding="utf-8").read()
    failures = []
    lines = readme_text.count("\n")
    if lines > MAX_README_LINES:
        failures.append(f"README.md has {lines} lines (at most {MAX_README_LINES}: the rest goes to docs/)")
    failures += [f"broken link {link}" for link in broken_links(source)]
    if not os.environ.get("DISPLAY"):
        sys.exit("readme_commands.py: no X display (run under xvfb-run)")

    commands = [c for c in sh_commands(readme_text) if not c.startswith("./scripts/")]
    folder = tempfile.mkdtemp(prefix="osteon-readme-")
    os.symlink(build, os.path.join(folder, "build"))
    os.symlink(os.path.join(source, "config"), os.path.join(folder, "config"))
    windows = 0
    for number, command in enumerate(commands, 1):
        first_line = command.split("\n")[0]
        started = time.monotonic()
        if opens_window(command):
            windows += 1
            problem = run_window_command(command, folder)
        else:
            problem = run_command(command, folder)
        print(f"[{number}/{len(commands)}] {time.monotonic() - started:5.1f} s  {first_line}", flush=True)
        if problem:
            failures.append(f"README command {number} ({first_line}): {problem}")
            break  # the commands after it build on its output
    if len(commands) < 20 or windows < 5:
        failures.append(f"only {len(commands)} commands ({windows} windows) found in the README's sh blocks")
    if failures:
        print("\n".join(failures), file=sys.stderr)
        print(f"(the commands' folder is kept: {folder})", file=sys.stderr)
        sys.exit(1)
    shutil.rmtree(folder)
    print(f"{len(commands)} README commands ran, {windows} of them windows")


if __name__ == "__main__":
    main()
