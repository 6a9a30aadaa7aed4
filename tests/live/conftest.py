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
