"""Checks of the paths a script was given, made before it runs anything: an SSP (a zip archive
with SystemStructure.ssd) or an FMU (one with modelDescription.xml) to read, a directory or a
file to write, and a program to run. fmpy, libcosim, subprocess and pathlib answer a missing
file, one of another kind, or a directory that is a file with a traceback, some after the runs;
these say why in one line, before."""

import os
import pathlib
import xml.etree.ElementTree as ET
import zipfile

DESCRIPTION = {"SSP": "SystemStructure.ssd", "FMU": "modelDescription.xml"}


def archive_problem(path, kind, shipped):
    """Why `path` is not an archive of `kind` ("SSP" or "FMU") whose description is XML, or None;
    `shipped` names the one the main job writes, for the message."""
    where = f"(the main job writes {shipped}: bash scripts/main.sh)"
    description = DESCRIPTION[kind]
    if not pathlib.Path(path).is_file():
        return f"{path}: no such file {where}"
    try:
        with zipfile.ZipFile(path) as z:
            ET.fromstring(z.read(description))
    except zipfile.BadZipFile:
        return f"{path}: not an {kind} (not a zip archive) {where}"
    except KeyError:
        return f"{path}: not an {kind} (no {description} in it) {where}"
    except ET.ParseError as e:
        return f"{path}: its {description} is not XML ({e})"
    return None


def directory_problem(path):
    """Why the directory `path` cannot be made or written in, or None: it, or the nearest of its
    parents that exists, is not a directory or not writable. Nothing is made here."""
    p = pathlib.Path(path).absolute()
    while not p.exists():
        p = p.parent
    if not p.is_dir():
        return f"{path}: {'it' if p == pathlib.Path(path).absolute() else p} is a file, not a directory"
    if not os.access(p, os.W_OK | os.X_OK):
        return f"{path}: cannot write in {p}"
    return None


def file_problem(path):
    """Why the file `path` cannot be written, or None: it is a directory, or its directory is
    missing or not writable."""
    p = pathlib.Path(path)
    if p.is_dir():
        return f"{path}: is a directory"
    parent = p.absolute().parent
    if not parent.is_dir():
        return f"{path}: no directory {parent}"
    if not os.access(parent, os.W_OK | os.X_OK):
        return f"{path}: cannot write in {parent}"
    return None


def program_problem(path):
    """Why `path` is not a program to run, or None."""
    p = pathlib.Path(path)
    if not p.is_file():
        return f"{path}: no such program (bash scripts/build_cli.sh builds the tool)"
    if not os.access(p, os.X_OK):
        return f"{path}: not executable"
    return None


def refuse_unusable(ap, args, **options):
    """End the script through argparse (status 2) at the first of `options` whose path in `args`
    it cannot use: each option's check is ("SSP" or "FMU", the shipped one's path), "directory",
    "file" or "program"; an option not given is passed over."""
    for option, check in options.items():
        path = getattr(args, option)
        if path is None:
            continue
        if isinstance(check, tuple):
            problem = archive_problem(path, *check)
        else:
            problem = {"directory": directory_problem, "file": file_problem, "program": program_problem}[check](path)
        if problem:
            ap.error(f"--{option.replace('_', '-')} {problem}")
