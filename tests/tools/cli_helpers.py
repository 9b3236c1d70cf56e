"""Shared checks for the command-line tests: a refused command and the files a run left."""

from pathlib import Path

from tools.cli import main


def refused(argv: list[str], capsys, *words: str) -> str:
    """Run the CLI; it must exit 2 with every word in its message and no traceback."""
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse: usage error
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2, f"{argv}: exit {code}, stderr {err!r}"
    assert "Traceback" not in err
    for w in words:
        assert w in err, f"{argv}: {w!r} not in {err!r}"
    return err


def files_under(p: Path) -> list[Path]:
    return sorted(q for q in p.rglob("*") if q.is_file())
