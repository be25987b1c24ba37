import os
import stat

import pytest

from prtar.fileio import atomic_path, atomic_write_bytes


def test_atomic_write_appears_whole_with_normal_permissions(tmp_path):
    target = tmp_path / "sub" / "out.bin"
    atomic_write_bytes(target, b"abc")
    assert target.read_bytes() == b"abc"
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE(target.stat().st_mode) == 0o666 & ~umask
    assert [p.name for p in target.parent.iterdir()] == ["out.bin"]


def test_failed_write_leaves_nothing(tmp_path):
    target = tmp_path / "out.png"
    with pytest.raises(RuntimeError), atomic_path(target) as tmp:
        assert tmp.suffix == ".png"
        tmp.write_bytes(b"half")
        raise RuntimeError("writer failed")
    assert list(tmp_path.iterdir()) == []


def test_a_name_without_suffix_gets_tmp_not_a_random_extension(tmp_path):
    with atomic_path(tmp_path / "out") as tmp:
        assert tmp.name.startswith(".out.") and tmp.suffix == ".tmp"
        tmp.write_bytes(b"x")
    assert (tmp_path / "out").read_bytes() == b"x"


def test_a_cancelled_run_replaces_nothing(tmp_path):
    from prtar import fileio

    target = tmp_path / "out.bin"
    target.write_bytes(b"old")
    fileio.request_cancel()
    try:
        with pytest.raises(KeyboardInterrupt), atomic_path(target) as tmp:
            tmp.write_bytes(b"new")  # the work finished after a swallowed Ctrl-C
    finally:
        fileio.clear_cancel()
    assert target.read_bytes() == b"old" and [p.name for p in tmp_path.iterdir()] == ["out.bin"]


def test_atomic_folder_keeps_the_earlier_folder_until_the_new_one_is_whole(tmp_path):
    from prtar import fileio
    from prtar.fileio import atomic_folder

    out = tmp_path / "report"
    out.mkdir()
    (out / "old.txt").write_text("first run")
    with pytest.raises(RuntimeError), atomic_folder(out) as tmp:
        (tmp / "half.txt").write_text("second run, interrupted")
        raise RuntimeError("interrupted")
    assert sorted(p.name for p in out.iterdir()) == ["old.txt"]
    with atomic_folder(out) as tmp:
        (tmp / "new.txt").write_text("third run")
    # not a mix of runs, and marked as prtar's own
    assert sorted(p.name for p in out.iterdir()) == [fileio.FOLDER_MARKER, "new.txt"]
    assert [p.name for p in tmp_path.iterdir()] == ["report"]


def test_remove_pending_clears_what_a_killed_write_leaves(tmp_path):
    from prtar import fileio

    ctx = atomic_path(tmp_path / "out.png")
    tmp = ctx.__enter__()  # a writer interrupted before its block ends
    assert tmp.exists()
    fileio.remove_pending()
    assert list(tmp_path.iterdir()) == []
