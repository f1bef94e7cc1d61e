import sys

from molstyle.cli.main import main

sys.exit(main())
