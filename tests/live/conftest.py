import signal

import pytest


@pytest.fixture
def igtl_server():
    """A pyigtl server on a free loopback port: ``(server, port)``; pyigtl installs its own SIGINT and
    SIGTERM handlers, which are put back afterwards."""
    pyigtl = pytest.importorskip("pyigtl")
    from .helpers import free_port

    handlers = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    port = free_port()
    server = pyigtl.OpenIGTLinkServer(port=port, local_server=True)
    try:
        yield server, port
    finally:
        server.stop()
        for s, h in handlers.items():
            signal.signal(s, h)


@pytest.fixture(scope="session")
def simulated(tmp_path_factory):
    """A simulated fetal-head sequence (48^3 at 2 mm, 8 frames) and ``echofusion run`` of it with
    the oracle labels: ``(sequence folder, batch run folder, config file)``."""
    from echofusion.cli.main import main
    from echofusion.simulate import SimulationConfig, simulate_sequence

    root = tmp_path_factory.mktemp("live-sim")
    seq = simulate_sequence(SimulationConfig(preset="fetal-head", frames=8, seed=3, size=48, spacing_mm=2.0),
                            root / "seq", progress=False)
    config = root / "config.toml"
    # --labels DIR gives the live oracle the outlines only: the batch run leaves the structures out too
    config.write_text("image_size_px = 96\nreport = false\n[compound]\nspacing_mm = 2.0\n"
                      "[tracking.structures]\nenabled = false\n")
    batch = root / "batch"
    assert main(["run", str(seq), str(batch), "--segmenter", "oracle", "--config", str(config), "--quiet"]) == 0
    return seq, batch, config
