import sys

from exudyn_mast.cli import main

sys.exit(main())
