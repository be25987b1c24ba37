from prtar.cli import entry

entry()
