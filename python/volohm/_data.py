"""Where the shared data lies, for the scenarios that read it (geb079, the
Moving AI maps)."""

import os
from pathlib import Path


def data_dir():
    """$VOLOHM_DATA_DIR; else the data installed beside this package
    (PREFIX/share/volohm/data for PREFIX/lib/pythonX.Y/site-packages/volohm);
    else "" (volohm's default: the source tree's ../shared/data)."""
    env = os.environ.get("VOLOHM_DATA_DIR")
    if env:
        return env
    here = Path(__file__).resolve().parent
    if len(here.parents) > 3:
        installed = here.parents[3] / "share" / "volohm" / "data"
        if installed.is_dir():
            return str(installed)
    return ""
