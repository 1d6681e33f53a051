"""scripts/setup.sh waits for the package manager's lock instead of failing at once (issue 38).

The script's functions are sourced into bash and run against lock files under the test's tmp folder,
held by a child process with an fcntl lock as dpkg and apt take them; the real dpkg and apt locks are
never touched and apt-get is a stand-in script on PATH. A few seconds in all.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import subprocess
import sys
import textwrap
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SETUP = ROOT / "scripts" / "setup.sh"

pytestmark = pytest.mark.skipif(shutil.which("bash") is None or sys.platform != "linux",
                                reason="the setup script is for Debian (bash, fcntl locks)")

HOLD = textwrap.dedent("""
    import fcntl, os, sys, time
    fd = os.open(sys.argv[1], os.O_RDWR | os.O_CREAT, 0o640)
    fcntl.lockf(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    print("held", flush=True)
    time.sleep(float(sys.argv[2]))
""")


@contextlib.contextmanager
def _holding(path: Path, seconds: float) -> Iterator[subprocess.Popen]:
    """Another process holding an fcntl write lock on ``path`` for ``seconds`` (s), entered once it holds it;
    ended (killed and reaped) on leaving."""
    proc = subprocess.Popen([sys.executable, "-c", HOLD, str(path), str(seconds)], stdout=subprocess.PIPE,
                            text=True)
    try:
        assert proc.stdout is not None and proc.stdout.readline().strip() == "held"
        yield proc
    finally:
        proc.kill()
        proc.wait()


def _bash(script: str, env: dict[str, str] | None = None, timeout: float = 30.0) -> subprocess.CompletedProcess:
    """Run ``script`` in bash after sourcing scripts/setup.sh (which then runs nothing by itself)."""
    return subprocess.run(["bash", "-c", f'source "{SETUP}"\n{script}'], capture_output=True, text=True,
                          timeout=timeout, env={**os.environ, "PY": sys.executable, **(env or {})})


def test_sourcing_runs_nothing():
    res = _bash("echo sourced")
    assert res.returncode == 0, res.stderr
    assert res.stdout == "sourced\n" and "setup:" not in res.stderr


def test_lock_holder_names_the_process(tmp_path):
    lock = tmp_path / "lock-frontend"
    free = _bash(f'lock_holder "{tmp_path / "missing"}" "{lock}"')
    assert free.returncode == 0 and free.stdout == ""
    with _holding(lock, 10) as proc:
        res = _bash(f'lock_holder "{tmp_path / "missing"}" "{lock}"')
    path, pid, comm = res.stdout.split()
    assert (path, pid) == (str(lock), str(proc.pid)) and comm.startswith("python")


def test_waits_for_the_lock_then_goes_on(tmp_path):
    lock = tmp_path / "lock-frontend"
    with _holding(lock, 1.5) as proc:
        t0 = time.monotonic()
        res = _bash(f'wait_for_locks 20 "{tmp_path / "lists-lock"}" "{lock}" && echo went-on')
    waited = time.monotonic() - t0
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip() == "went-on"
    assert 1.0 <= waited < 15.0
    assert f"holds the package manager's lock {lock} (pid {proc.pid}" in res.stderr
    assert "at most 20 s" in res.stderr and "lock is free after" in res.stderr


def test_gives_up_after_the_timeout_with_a_clear_message(tmp_path):
    lock = tmp_path / "lock"
    with _holding(lock, 30.0) as proc:
        t0 = time.monotonic()
        res = _bash(f'wait_for_locks 1 "{lock}" || echo "gave-up $?"')
    assert time.monotonic() - t0 < 10.0
    assert res.stdout.strip() == "gave-up 1"
    assert "gave up after" in res.stderr and f"{lock} is still held by pid {proc.pid}" in res.stderr
    assert "HYPARSHIELD_APT_LOCK_TIMEOUT" in res.stderr


def _fake_apt_get(bindir: Path, fail_times: int) -> Path:
    """An apt-get stand-in: fails as apt does on a held lock ``fail_times`` times, then succeeds; logs its args."""
    bindir.mkdir()
    count, log = bindir / "count", bindir / "log"
    count.write_text("0")
    fake = bindir / "apt-get"
    fake.write_text(textwrap.dedent(f"""\
        #!/usr/bin/env bash
        echo "$*" >> "{log}"
        n=$(cat "{count}"); echo $((n + 1)) > "{count}"
        if [ "$n" -lt {fail_times} ]; then
            echo "E: Could not get lock /var/cache/apt/archives/lock. It is held by process 1 (apt-get)" >&2
            exit 100
        fi
        echo "installed"
    """))
    fake.chmod(0o755)
    return log


_as_root = pytest.mark.skipif(os.geteuid() != 0, reason="as another user apt_get runs apt-get through sudo")


@_as_root
def test_apt_get_waits_for_the_lock_and_retries_a_lock_failure(tmp_path):
    log = _fake_apt_get(tmp_path / "bin", fail_times=1)
    lock = tmp_path / "lists-lock"
    with _holding(lock, 1.0):
        res = _bash(f'APT_LOCKS=("{lock}")\napt_get install -y -qq hello && echo ok',
                    env={"PATH": f"{tmp_path / 'bin'}:{os.environ['PATH']}", "HYPARSHIELD_APT_LOCK_TIMEOUT": "20"})
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip() == "ok"  # apt-get's own output is discarded
    calls = log.read_text().splitlines()
    assert len(calls) == 2  # the lock failure was retried once
    assert all(c.startswith("-o DPkg::Lock::Timeout=") and c.endswith("install -y -qq hello") for c in calls)
    assert "holds the package manager's lock" in res.stderr


@_as_root
def test_apt_get_passes_other_failures_through_at_once(tmp_path):
    bindir = tmp_path / "bin"
    bindir.mkdir()
    fake = bindir / "apt-get"
    fake.write_text("#!/usr/bin/env bash\necho 'E: Unable to locate package nosuch' >&2\nexit 100\n")
    fake.chmod(0o755)
    t0 = time.monotonic()
    res = _bash(f'APT_LOCKS=("{tmp_path / "lock"}")\napt_get install nosuch || echo "rc $?"',
                env={"PATH": f"{bindir}:{os.environ['PATH']}"})
    assert time.monotonic() - t0 < 5.0
    assert res.stdout.strip() == "rc 100" and "Unable to locate package nosuch" in res.stderr
    bad = _bash("apt_get update || echo \"rc $?\"", env={"HYPARSHIELD_APT_LOCK_TIMEOUT": "soon"})
    assert bad.stdout.strip() == "rc 2" and "whole number of seconds" in bad.stderr
