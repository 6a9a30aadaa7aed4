"""The ``echofusion`` command line: one module per command, each with ``add_arguments`` and ``run``.

Command modules import only the standard library at the top; the heavy work is imported inside
``run`` so that ``echofusion --help`` stays fast.
"""
