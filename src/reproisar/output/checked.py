"""Files written whole or not at all, with their SHA-256 beside them: the tables, and the committed outputs (the
figures, the report pages, REPRODUCTION.md, BEYOND.md), so that the workflow's guard can tell a truncated or
edited file from the one its job wrote and have that job rebuild it.

A leaf module (the standard library only): every writer can use it without widening what its rule's rerun closure
holds (``reproisar.jobs.files``)."""

from __future__ import annotations

import hashlib
import io
import os
from pathlib import Path

#: the largest checksum file read [bytes]: a checksum line is under 100 bytes
_CHECKSUM_BYTES = 256


def atomic_write(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary name in the same folder, then rename: a reader sees the old
    file or the new one, never a part; a failure (a full disk, a read-only folder) leaves no temporary file."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        with open(tmp, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def checksum_path(path: str | Path) -> Path:
    """Where a file's checksum lives: ``<file>.sha256`` beside it.

    One file per checked file, not one manifest per folder: the job that writes a file writes its checksum,
    atomically, and nothing else does. Several jobs write into one folder at once (the imaging runs, the map's
    batches, a set's figures and its imaging figure, jobs of a cluster profile on a shared file system), so a shared
    manifest would need a lock around every update."""
    return Path(f"{path}.sha256")


def write_with_checksum(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` and its SHA-256 and size to :func:`checksum_path`, each atomically."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(path, data)
    atomic_write(checksum_path(path), f"{hashlib.sha256(data).hexdigest()}  {len(data)}\n".encode())


def write_text_with_checksum(path: str | Path, text: str) -> str:
    """A text file (UTF-8) by :func:`write_with_checksum`; returns ``text``."""
    write_with_checksum(path, text.encode("utf-8"))
    return text


def save_figure(fig, path: str | Path, **savefig_kwargs) -> None:
    """A matplotlib figure saved to ``path`` (its format from the suffix) by :func:`write_with_checksum`."""
    buf = io.BytesIO()
    fig.savefig(buf, format=Path(path).suffix.lstrip("."), **savefig_kwargs)
    write_with_checksum(path, buf.getvalue())


def save_png_and_pdf(fig, out_png: str | Path, title: str = "") -> None:
    """A study's figure under its ``title`` (none if empty) as ``out_png`` (150 dpi) and the PDF beside it (without a
    creation date, so that the same table gives the same bytes), each by :func:`save_figure`; the figure is closed."""
    import matplotlib.pyplot as plt

    out_png = Path(out_png)
    if title:
        fig.suptitle(title, fontsize=9)
    save_figure(fig, out_png, dpi=150)
    save_figure(fig, out_png.with_suffix(".pdf"), metadata={"CreationDate": None})
    plt.close(fig)


def file_digest(path: str | Path) -> tuple[int, str]:
    """(size [bytes], SHA-256 hex digest) of a file, read in blocks (a huge file is hashed, not held in memory)."""
    h, n = hashlib.sha256(), 0
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
            n += len(block)
    return n, h.hexdigest()


def file_problem(path: str | Path) -> str | None:
    """Why a file written by :func:`write_with_checksum` cannot be used (missing, or its checksum file missing,
    malformed, or differing from the file: edited or truncated), or None."""
    path, side = Path(path), checksum_path(path)
    if not path.is_file():
        return f"{path}: missing"
    try:
        if not side.is_file():  # missing, a folder, or a FIFO (which would block a read)
            raise ValueError
        with open(side, "rb") as fh:  # a larger file is not a checksum file
            digest, size = fh.read(_CHECKSUM_BYTES).decode("utf-8").split()
        size = int(size)
    except (OSError, ValueError, UnicodeDecodeError):  # missing, unreadable, or a size that is not an integer
        return f"{path}: its checksum file {side.name} is missing or malformed (edited, or an older version)"
    n, got = file_digest(path)
    if n != size or got != digest:
        return f"{path}: {n} bytes whose SHA-256 differs from the {size} bytes recorded in {side.name}: edited"
    return None
