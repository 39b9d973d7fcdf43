"""``truespline serve``: the browser editor on a local server."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser(
        "serve",
        help="the browser editor: drag the ends, see every minimal-energy curve live",
        description="Serve the editor and its JSON API (POST /api/solve, GET /api/health).",
    )
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1, this machine only)")
    p.add_argument("--port", type=int, default=8765, help="port (default 8765)")
    p.set_defaults(run=run)


def run(args) -> int:
    import socket

    import uvicorn

    from truespline.server.app import create_app

    if not 0 <= args.port <= 65535:
        raise ValueError(f"--port must be from 0 to 65535, got {args.port}")
    try:
        socket.getaddrinfo(args.host, args.port, type=socket.SOCK_STREAM)
    except (socket.gaierror, UnicodeError) as e:
        raise ValueError(f"--host {args.host!r} is not an address this machine can listen on ({e})") from None
    print(f"truespline editor at http://{args.host}:{args.port}/  (Ctrl-C to stop)", flush=True)
    uvicorn.run(create_app(), host=args.host, port=args.port, log_level="warning")
    return 0
