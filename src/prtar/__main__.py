from prtar.cli import main

raise SystemExit(main())
