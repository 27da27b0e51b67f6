"""The 3-D viewer of a plan: the same self-contained viewer.html that `manipopt solve` writes."""

import os
import pathlib
import tempfile
import webbrowser
from typing import Optional, Union

from ._manipopt import Result

PathLike = Union[str, "os.PathLike[str]"]


def view(result: Result, out_dir: Optional[PathLike] = None, open_browser: bool = False,
         time: Optional[float] = None) -> pathlib.Path:
    """Writes the plan's outputs (result.write) into out_dir, or a new temporary folder, and
    returns the path of its viewer.html. open_browser=True also opens it in the default browser,
    at `time` seconds if given (the page's #t=SECONDS). A config with output.viewer: false writes
    no viewer: that is a ValueError here."""
    folder = pathlib.Path(out_dir) if out_dir is not None else pathlib.Path(
        tempfile.mkdtemp(prefix="manipopt_view_"))
    result.write(str(folder))
    page = folder / "viewer.html"
    if not page.is_file():
        raise ValueError(f"{page}: not written (the config sets output.viewer: false)")
    if open_browser:
        webbrowser.open(page.resolve().as_uri() + (f"#t={time:g}" if time is not None else ""))
    return page
