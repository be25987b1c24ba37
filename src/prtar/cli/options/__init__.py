"""The commands' parsers, one module per command (named as its run's in ``prtar.cli``), each
with ``register(subparsers)``, which adds the command's sub-parser: its options, defaults and
help.

They import only :mod:`prtar.cli._common` (argparse additions, no numpy, no library), so that
``prtar COMMAND --help`` builds the parser without loading what the command runs; the run
(``prtar.cli.COMMAND.run``) loads when the command runs (``prtar.cli.command_module``).
"""
