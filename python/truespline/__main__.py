import sys

from truespline.cli import main

sys.exit(main())
