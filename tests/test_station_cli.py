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


def _self_signed(folder):
    """A self-signed certificate for 127.0.0.1 (cryptography, an asyncua dependency)."""
    import datetime as dt
    import ipaddress

    from cryptography import x509
    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import NameOID

    key = ec.generate_private_key(ec.SECP256R1())
    name = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, "127.0.0.1")])
    now = dt.datetime.now(dt.timezone.utc)
    cert = (x509.CertificateBuilder().subject_name(name).issuer_name(name).public_key(key.public_key())
            .serial_number(x509.random_serial_number()).not_valid_before(now - dt.timedelta(minutes=1))
            .not_valid_after(now + dt.timedelta(days=1))
            .add_extension(x509.SubjectAlternativeName([x509.IPAddress(ipaddress.ip_address("127.0.0.1"))]), critical=False)
            .sign(key, hashes.SHA256()))
    certfile, keyfile = folder / "cert.pem", folder / "key.pem"
    certfile.write_bytes(cert.public_bytes(serialization.Encoding.PEM))
    keyfile.write_bytes(key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                                          serialization.NoEncryption()))
    return certfile, keyfile


def test_serve_over_tls_marks_cookies_secure(tmp_path):
    import json
    import ssl

    certfile, keyfile = _self_signed(tmp_path)
    db = tmp_path / "r.db"
    r = runner.invoke(cli_app, ["users", "add", "v1", "--role", "viewer", "--db", str(db), "--password-stdin"],
                      input="password-v1\n")
    assert r.exit_code == 0, r.output
    port = free_port()
    p = subprocess.Popen(_wingalign() + ["serve", "--db", str(db), "--port", str(port), "--ssl-certfile", str(certfile),
                                         "--ssl-keyfile", str(keyfile)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    ctx = ssl.create_default_context(cafile=str(certfile))  # verified against our certificate
    try:
        t_end = time.monotonic() + 60
        while True:
            try:
                req = urllib.request.Request(f"https://127.0.0.1:{port}/api/login", method="POST",
                                             data=json.dumps({"user": "v1", "password": "password-v1"}).encode(),
                                             headers={"content-type": "application/json"})
                with urllib.request.urlopen(req, timeout=5, context=ctx) as resp:
                    cookie = resp.headers["set-cookie"]
                break
            except urllib.error.URLError:
                assert p.poll() is None, p.stdout.read()
                assert time.monotonic() < t_end, "the TLS server did not answer"
                time.sleep(0.2)
        assert "Secure" in cookie and "HttpOnly" in cookie and "SameSite=strict" in cookie
    finally:
        p.send_signal(signal.SIGINT)
        out, _ = p.communicate(timeout=30)
    assert f"https://127.0.0.1:{port}/" in out
