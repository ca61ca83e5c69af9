"""``wingalign serve``: a real server process on a free loopback port; bad options exit 2."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import urllib.request

from typer.testing import CliRunner

from station_kit import free_port
from wingalign.cli import app as cli_app

runner = CliRunner()


def _wingalign():
    return [os.path.join(os.path.dirname(sys.executable), "wingalign")]


def test_serve_listens_on_loopback_and_stops_on_sigint(tmp_path):
    port = free_port()
    p = subprocess.Popen(_wingalign() + ["serve", "--db", str(tmp_path / "r.db"), "--port", str(port)],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        t_end = time.monotonic() + 60
        while True:
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/login", timeout=5) as r:
                    body = r.read().decode()
                    assert r.status == 200 and 'id="login-form"' in body
                    assert "default-src 'self'" in r.headers["content-security-policy"]
                break
            except OSError:
                assert p.poll() is None, p.stdout.read()
                assert time.monotonic() < t_end, "the server did not answer"
                time.sleep(0.2)
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/api/sessions", timeout=5) as r:
            raise AssertionError(f"unauthenticated API answered {r.status}")
    except urllib.error.HTTPError as exc:
        assert exc.code == 401
    finally:
        p.send_signal(signal.SIGINT)
        out, _ = p.communicate(timeout=30)
    assert p.returncode == 0, out
    assert f"http://127.0.0.1:{port}/" in out
    assert (tmp_path / "r.db").is_file()


def test_serve_bad_options_exit_2(tmp_path):
    db = str(tmp_path / "r.db")
    r = runner.invoke(cli_app, ["serve", "--db", db, "--ssl-certfile", str(tmp_path / "none.pem"), "--ssl-keyfile", str(tmp_path / "k.pem")])
    assert r.exit_code == 2 and "no such file" in r.output
    r = runner.invoke(cli_app, ["serve", "--db", db, "--ssl-certfile", str(tmp_path / "none.pem")])
    assert r.exit_code == 2 and "go together" in r.output
    r = runner.invoke(cli_app, ["serve", "--db", db, "--cell", str(tmp_path / "missing.toml")])
    assert r.exit_code == 2 and "missing.toml" in r.output
    r = runner.invoke(cli_app, ["serve", "--db", str(tmp_path / "no" / "r.db")])
    assert r.exit_code == 2 and "does not exist" in r.output
