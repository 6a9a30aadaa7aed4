from echofusion.cli.main import main

raise SystemExit(main())
