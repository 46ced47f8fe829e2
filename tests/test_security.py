"""Security (issue 26): only libraries we built are loaded, from folders only we can write; the
Dask link is TLS with certificates.

The planted library of these tests is real code: its constructor writes a marker file when it
is loaded, so "nothing loaded" is checked by the marker's absence (and the control cases show
the same library *is* loaded once the folder is made safe, i.e. the check is what stops it)."""
import csv
import datetime
import hashlib
import json
import os
import shutil
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import pytest

from pushslider_cg import sweep
from pushslider_cg.dynamics import native, trusted_build
from pushslider_cg.sweeps import engines as sweep_engines
from pushslider_cg.sweeps import rows as sweep_rows

REPO = Path(__file__).resolve().parent.parent
needs_gcc = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is needed to build the libraries")
TINY = ["--seed", "5", "--set", "scenario.duration=1.2", "--perturb-max", "0", "0.01", "15", "0.005",
        "--noise-std", "0", "0.0003", "0.3", "0", "--quiet", "--no-plot"]
RUN = [sys.executable, "-m", "pushslider_cg.run", "--set", "scenario.duration=0.3", "--no-plots", "--quiet"]
OTHER_UID = 54321  # a uid no test process runs as

PLANT = r"""
#include <stdio.h>
#include <stdlib.h>
__attribute__((constructor)) static void planted(void) {
    const char *p = getenv("PSCG_TEST_MARKER");
    FILE *f = p ? fopen(p, "w") : NULL;
    if (f) { fputs("the planted library ran\n", f); fclose(f); }
}
"""


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def env_with(**extra) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith("PUSHSLIDER_CG_")}
    env.update({k: str(v) for k, v in extra.items()})
    return env


def plant_library(root: Path, tmp_path: Path) -> Path:
    """A cache root holding a foreign library in the model's folder, with a stamp that matches it
    (model hash, source hash and the library's own sha256): the attack of the issue."""
    folder = root / native.model_hash()[:16]
    folder.mkdir(parents=True)
    src = tmp_path / "plant.c"
    src.write_text(PLANT)
    lib = native.library_path(folder)
    subprocess.run(["gcc", "-shared", "-fPIC", str(src), "-o", str(lib)], check=True)
    native._stamp_path(lib).write_text(f"{native._expected_stamp(native.generated_dir())} {sha256(lib)}\n")
    for d in (root, folder):
        os.chmod(d, 0o700)
    return lib


def load_in_a_subprocess(root: Path, marker: Path) -> subprocess.CompletedProcess:
    code = "from pushslider_cg.dynamics import native; native.load()"
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO,
                          env=env_with(PUSHSLIDER_CG_BUILD=root, PSCG_TEST_MARKER=marker))


def run_command(root: Path, marker: Path, tmp_path: Path) -> subprocess.CompletedProcess:
    return subprocess.run([*RUN, "--out", str(tmp_path / "out")], capture_output=True, text=True, cwd=REPO,
                          env=env_with(PUSHSLIDER_CG_BUILD=root, PSCG_TEST_MARKER=marker), timeout=120)


# --------------------------------------------------------------------------- the library cache
@needs_gcc
@pytest.mark.parametrize("where,mode", [("root", 0o777), ("model folder", 0o770), ("library", 0o775)])
def test_a_group_or_world_writable_build_folder_or_library_is_refused_and_nothing_is_loaded(tmp_path, where, mode):
    root = tmp_path / "cache"
    lib = plant_library(root, tmp_path)
    marker = tmp_path / "marker"
    bad = {"root": root, "model folder": lib.parent, "library": lib}[where]
    os.chmod(bad, mode)
    p = run_command(root, marker, tmp_path)
    assert p.returncode == 2, p.stderr
    err = p.stderr.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: refusing to load compiled code"), p.stderr
    assert f"{bad}: it is writable by" in err[0] and f"{mode:04o}" in err[0]
    assert (f"chmod 700 {bad}" if bad.is_dir() else f"chmod go-w {bad}") in err[0] and "PUSHSLIDER_CG_BUILD" in err[0]
    assert not marker.exists() and not (tmp_path / "out").exists()
    assert sha256(lib) == native._stamp_path(lib).read_text().split()[2]  # refused, not rebuilt over
    # the control: made private again, the same library is loaded (so the check is what stopped it)
    os.chmod(bad, 0o700 if bad.is_dir() else 0o755)
    assert load_in_a_subprocess(root, marker).returncode != 0  # it has none of the model's functions
    assert marker.read_text() == "the planted library ran\n"


@needs_gcc
@pytest.mark.parametrize("where", ["root", "model folder", "library"])
def test_a_build_folder_or_library_owned_by_another_user_is_refused(tmp_path, where):
    if os.getuid() != 0:
        pytest.skip("only root can give a file to another user (os.chown); the permission-bit tests cover the rest")
    root = tmp_path / "cache"
    lib = plant_library(root, tmp_path)
    marker = tmp_path / "marker"
    bad = {"root": root, "model folder": lib.parent, "library": lib}[where]
    os.chown(bad, OTHER_UID, -1)  # mode 0700 / 0755: only the owner is "wrong"
    p = run_command(root, marker, tmp_path)
    assert p.returncode == 2, p.stderr
    err = p.stderr.strip().splitlines()
    assert len(err) == 1 and f"{bad}: it is owned by uid {OTHER_UID}, not by you (uid 0)" in err[0], p.stderr
    assert not marker.exists()
    os.chown(bad, 0, -1)  # the control
    load_in_a_subprocess(root, marker)
    assert marker.exists()


def test_a_symlinked_cache_root_pointing_at_another_users_folder_is_refused(tmp_path, monkeypatch):
    if os.getuid() != 0:
        pytest.skip("only root can give a folder to another user (os.chown)")
    theirs = tmp_path / "theirs"
    theirs.mkdir(mode=0o700)
    os.chown(theirs, OTHER_UID, -1)
    (tmp_path / "cache").symlink_to(theirs)
    monkeypatch.setenv(native.ENV_BUILD, str(tmp_path / "cache"))
    with pytest.raises(native.UnsafeBuildFolder, match=f"owned by uid {OTHER_UID}"):
        native.ensure_library()
    assert not list(theirs.iterdir())  # nothing built into it either


def test_the_sweep_and_build_commands_refuse_an_unsafe_cache_with_exit_2(tmp_path, monkeypatch, capsys):
    root = tmp_path / "cache"
    root.mkdir()
    os.chmod(root, 0o757)
    monkeypatch.setenv(native.ENV_BUILD, str(root))
    assert sweep.main([*TINY, "--runs", "1", "--workers", "1", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"build folder {root}: it is writable by others (mode 0757)" in err
    assert not (tmp_path / "o").exists() and not list(root.iterdir())
    from pushslider_cg import build

    assert build.main([]) == 2
    assert f"chmod 700 {root}" in capsys.readouterr().err and not list(root.iterdir())


@needs_gcc
def test_a_library_changed_after_the_build_is_rebuilt_not_loaded(tmp_path, monkeypatch):
    monkeypatch.setenv(native.ENV_BUILD, str(tmp_path / "cache"))
    lib = native.ensure_library()
    built = sha256(lib)
    assert native._stamp_path(lib).read_text().split()[2] == built and native.library_is_current()
    data = bytearray(lib.read_bytes())
    data[len(data) // 2] ^= 0xFF  # one byte changed after the build (the stamp still matches the sources)
    lib.write_bytes(bytes(data))
    assert sha256(lib) != built and not native.library_is_current()
    assert native.ensure_library() == lib
    assert sha256(lib) == native._stamp_path(lib).read_text().split()[2] == built and native.library_is_current()
    native.NativeModel(lib).fn["pscg_dynamics"]([0, 0, 0, 0], [0.05, 0], [0.0344, 0.3, 0.09])


@needs_gcc
def test_a_c_controller_library_changed_after_the_build_is_rebuilt_and_never_loaded(tmp_path):
    from pushslider_cg.embedded import ccontroller, controller_codegen

    out = tmp_path / "controller"
    # a copy of the cache's build (shared with the other tests): one compile here, the rebuild this test
    # is about, instead of two (~3.5 s of the default run); the stamp holds no path, so the copy is current
    shutil.copytree(controller_codegen.ensure(), out, ignore=shutil.ignore_patterns(".pscg_fom_*", "*.lock"))
    assert controller_codegen.ensure(out_dir=out) == out
    lib = out / controller_codegen.LIBRARY
    built = sha256(lib)
    assert controller_codegen.library_sha256(out) == built
    lib.write_bytes(lib.read_bytes() + b"\0")  # changed after the build
    with pytest.raises(controller_codegen.ControllerBuildError, match="bytes differ from the sha256"):
        ccontroller._load_private_copy(lib)  # the loader itself refuses it
    from pushslider_cg.dynamics.params import MPCSettings
    from pushslider_cg.mpc.families import paper_families

    assert not controller_codegen.is_current(out, MPCSettings(), dict(paper_families(MPCSettings().N)))
    with ccontroller.CFOMController(build_dir=out) as c:  # ensure() rebuilds, then it loads
        assert c.nfam == 3
    assert sha256(lib) == controller_codegen.library_sha256(out)
    assert not [p.name for p in out.iterdir() if p.name.startswith(".pscg_fom_")]  # the private copies are gone
    os.chmod(out, 0o770)
    with pytest.raises(native.UnsafeBuildFolder, match=f"chmod 700 {out}"):
        ccontroller.CFOMController(build_dir=out)


# umask 000 is the default run's case: it would leave every folder 0777 and the library world-writable,
# so it catches whatever 022 would; 022 (the usual one, two more builds of ~4 s) runs with -m slow
@needs_gcc
@pytest.mark.parametrize("umask", [pytest.param(0o022, marks=pytest.mark.slow), 0o000])
def test_a_fresh_cache_is_created_0700_whatever_the_umask(tmp_path, monkeypatch, umask):
    from pushslider_cg.embedded import controller_codegen

    root = tmp_path / "a" / "b" / "cache"
    monkeypatch.setenv(native.ENV_BUILD, str(root))
    old = os.umask(umask)
    try:
        lib = native.ensure_library()
        controller = controller_codegen.ensure()
    finally:
        os.umask(old)
    for d in (tmp_path / "a", tmp_path / "a" / "b", root, lib.parent, controller, controller / "obj"):
        assert stat.S_IMODE(d.stat().st_mode) == 0o700, d
    assert not stat.S_IMODE(lib.stat().st_mode) & 0o022
    assert controller.parent == lib.parent and controller_codegen.library_sha256(controller) == \
        sha256(controller / controller_codegen.LIBRARY)


def test_make_private_dirs_leaves_existing_folders_alone_and_the_chain_stops_at_the_root(tmp_path):
    (tmp_path / "x").mkdir(mode=0o755)
    trusted_build.make_private_dirs(tmp_path / "x" / "y" / "z")
    assert stat.S_IMODE((tmp_path / "x").stat().st_mode) == 0o755
    assert stat.S_IMODE((tmp_path / "x" / "y" / "z").stat().st_mode) == 0o700
    assert trusted_build.chain(tmp_path / "x" / "y" / "z", tmp_path / "x") == [
        tmp_path / "x", tmp_path / "x" / "y", tmp_path / "x" / "y" / "z"]
    assert trusted_build.chain(Path("/elsewhere/lib.so"), tmp_path) == [Path("/elsewhere"), Path("/elsewhere/lib.so")]


# --------------------------------------------------------------------------- the Dask link
def test_tls_options_are_checked_before_any_work(tmp_path, capsys):
    cert = tmp_path / "cert.pem"
    self_signed(cert, tmp_path / "key.pem")
    base = [*TINY, "--runs", "1", "--engine", "dask", "--out", str(tmp_path / "o")]
    cases = [
        (["--scheduler", "tls://127.0.0.1:1", "--tls-ca-file", str(tmp_path / "none.pem"), "--tls-cert", str(cert)],
         f"--tls-ca-file {tmp_path / 'none.pem'}: no such file"),
        (["--scheduler", "tls://127.0.0.1:1"], "--scheduler tls://127.0.0.1:1 needs the cluster's certificates"),
        (["--scheduler", "tcp://127.0.0.1:1", "--tls-cert", str(cert)], "apply to a tls:// scheduler"),
        (["--tls-local", "--scheduler", "tls://127.0.0.1:1"], "--tls-local starts a local cluster"),
        (["--scheduler", "tls://127.0.0.1:1", "--tls-ca-file", str(cert), "--tls-cert", str(tmp_path / "key.pem"),
          "--tls-key", str(cert)], "do not load"),
    ]
    for args, needle in cases:
        assert sweep.main([*base, *args]) == 2, args
        err = capsys.readouterr().err
        assert needle in err and err.count("\n") == 1, (args, err)
        assert not (tmp_path / "o").exists()
    assert sweep.main([*TINY, "--runs", "1", "--tls-local", "--out", str(tmp_path / "o")]) == 2
    assert "the --tls-* options need --engine dask" in capsys.readouterr().err


def test_a_plain_tcp_scheduler_off_the_loopback_is_warned_about_before_connecting(tmp_path, capsys, monkeypatch):
    for address in ("tcp://127.0.0.1:8786", "tcp://localhost:8786", "tcp://[::1]:8786", "tls://10.0.0.5:8786", None):
        assert sweep_engines.link_warnings(address) == [], address
    for address in ("tcp://10.0.0.5:8786", "tcp://cluster.example.org:8786", "10.0.0.5:8786"):
        (w,) = sweep_engines.link_warnings(address)
        assert f"{address} is reached without TLS" in w and "--tls-ca-file" in w and "run code" in w

    def refuse(self):
        raise ValueError("cannot connect (test)")
    monkeypatch.setattr(sweep_engines.DaskEngine, "__enter__", refuse)
    assert sweep.main([*TINY, "--runs", "1", "--engine", "dask", "--scheduler", "tcp://10.0.0.5:8786",
                       "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.splitlines()
    assert err[0].startswith("warning: the Dask scheduler tcp://10.0.0.5:8786 is reached without TLS")
    assert err[-1] == "error: cannot connect (test)"


def self_signed(cert_path: Path, key_path: Path, name: str = "pscg-test-cluster") -> None:
    """A self-signed certificate (its own CA) and its key, as PEM files."""
    x509 = pytest.importorskip("cryptography.x509")
    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import NameOID

    key = ec.generate_private_key(ec.SECP256R1())
    subject = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, name)])
    now = datetime.datetime.now(datetime.timezone.utc)
    cert = (x509.CertificateBuilder().subject_name(subject).issuer_name(subject).public_key(key.public_key())
            .serial_number(x509.random_serial_number()).not_valid_before(now - datetime.timedelta(minutes=5))
            .not_valid_after(now + datetime.timedelta(days=1))
            .add_extension(x509.BasicConstraints(ca=True, path_length=None), critical=True)
            .add_extension(x509.SubjectAlternativeName([x509.DNSName(name)]), critical=False)
            .sign(key, hashes.SHA256()))
    cert_path.write_bytes(cert.public_bytes(serialization.Encoding.PEM))
    key_path.write_bytes(key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                                           serialization.NoEncryption()))
    os.chmod(key_path, 0o600)


def tls_args(d: Path, name: str = "cluster") -> list[str]:
    return ["--tls-ca-file", str(d / f"{name}.pem"), "--tls-cert", str(d / f"{name}.pem"),
            "--tls-key", str(d / f"{name}-key.pem")]


def deterministic(path: Path) -> list[dict]:
    rows = list(csv.DictReader(path.open(newline="")))
    return [{k: v for k, v in r.items() if k not in sweep_rows.TIMING_FIELDS} for r in rows]


def run_sweep(out: Path, *args, timeout=120) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pushslider_cg.sweep", *TINY, "--out", str(out), *args],
                          capture_output=True, text=True, cwd=REPO, timeout=timeout, env=env_with())


@pytest.fixture(scope="module")
def tls_cluster(tmp_path_factory):
    """A Dask scheduler and two workers on 127.0.0.1, each its own process, speaking TLS with the
    certificate of the cluster (self-signed, its own CA); a second certificate is a stranger's."""
    distributed = pytest.importorskip("distributed")
    d = tmp_path_factory.mktemp("tls")
    self_signed(d / "cluster.pem", d / "cluster-key.pem")
    self_signed(d / "stranger.pem", d / "stranger-key.pem", "stranger")
    cli = [sys.executable, "-m"]
    procs = [subprocess.Popen([*cli, "distributed.cli.dask_scheduler", "--protocol", "tls", "--host", "127.0.0.1",
                               "--port", "0", "--no-dashboard", "--dashboard-address", "127.0.0.1:0",
                               *tls_args(d), "--scheduler-file", str(d / "scheduler.json")],
                              stdout=subprocess.DEVNULL, stderr=(d / "scheduler.log").open("w"),
                              start_new_session=True, cwd=REPO)]
    try:
        t_end, address = time.monotonic() + 30, None
        while address is None:
            try:
                address = json.loads((d / "scheduler.json").read_text())["address"]
            except (FileNotFoundError, json.JSONDecodeError, KeyError):
                assert time.monotonic() < t_end and procs[0].poll() is None, (d / "scheduler.log").read_text()
                time.sleep(0.05)
        assert address.startswith("tls://127.0.0.1:")
        procs += [subprocess.Popen([*cli, "distributed.cli.dask_worker", address, "--host", "127.0.0.1",
                                    "--nthreads", "1", "--no-dashboard", *tls_args(d), "--name", f"w{i}"],
                                   stdout=subprocess.DEVNULL, stderr=(d / f"worker{i}.log").open("w"),
                                   start_new_session=True, cwd=REPO) for i in range(2)]
        security = distributed.Security(tls_ca_file=str(d / "cluster.pem"), tls_client_cert=str(d / "cluster.pem"),
                                        tls_client_key=str(d / "cluster-key.pem"), require_encryption=True)
        with distributed.Client(address, timeout=20, security=security) as c:
            c.wait_for_workers(2, timeout=60)
        yield address, d, security
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p in reversed(procs):
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait(timeout=10)


@pytest.mark.slow
def test_a_sweep_over_tls_gives_the_rows_of_the_process_pool(tmp_path, tls_cluster):
    address, d, _ = tls_cluster
    n = 4
    ref = run_sweep(tmp_path / "pool", "--runs", str(n), "--workers", "2")
    assert ref.returncode == 0, ref.stderr
    rows = deterministic(tmp_path / "pool" / "runs.csv")
    assert len(rows) == n and len({r["final_error_y_mm"] for r in rows}) > 1  # the runs differ
    remote = run_sweep(tmp_path / "tls", "--runs", str(n), "--engine", "dask", "--scheduler", address, *tls_args(d))
    assert remote.returncode == 0, remote.stderr
    assert f"2 workers (2 threads) of the Dask cluster at {address} over TLS" in remote.stderr
    assert "warning" not in remote.stderr
    local = run_sweep(tmp_path / "local", "--runs", str(n), "--engine", "dask", "--workers", "2", "--tls-local")
    assert local.returncode == 0, local.stderr
    assert "2 workers (2 threads) of a local Dask cluster over TLS" in local.stderr
    for out in ("tls", "local"):
        assert deterministic(tmp_path / out / "runs.csv") == rows, out


@pytest.mark.slow
def test_a_worker_or_client_without_the_clusters_certificate_cannot_join(tmp_path, tls_cluster):
    distributed = pytest.importorskip("distributed")
    address, d, security = tls_cluster
    cli = [sys.executable, "-m", "distributed.cli.dask_worker", address, "--host", "127.0.0.1", "--nthreads", "1",
           "--no-dashboard", "--death-timeout", "5"]
    for name, extra, why in [("stranger", tls_args(d, "stranger"), "CERTIFICATE_VERIFY_FAILED"),
                             ("nocert", [], "TLS expects a `ssl_context`")]:
        p = subprocess.run([*cli, *extra, "--name", name], capture_output=True, text=True, cwd=REPO, timeout=60)
        print(f"--- the {name} worker's error:\n" + "\n".join(
            line for line in p.stderr.splitlines() if why in line or "failed to start" in line))
        assert p.returncode != 0 and why in p.stderr, p.stderr[-2000:]
    with distributed.Client(address, timeout=20, security=security) as c:
        names = sorted(w["name"] for w in c.scheduler_info()["workers"].values())
    assert names == ["w0", "w1"]  # neither joined
    stranger = run_sweep(tmp_path / "o", "--runs", "1", "--engine", "dask", "--scheduler", address,
                         *tls_args(d, "stranger"), timeout=60)
    print("--- the stranger client's error:\n" + stranger.stderr)
    assert stranger.returncode == 2
    assert f"error: cannot connect to the Dask scheduler at {address}" in stranger.stderr
    assert not (tmp_path / "o" / "runs.csv").exists()
