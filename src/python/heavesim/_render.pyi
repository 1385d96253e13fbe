# Type stubs of heavesim._render (src/python/frames/frames_module.cc), by hand; held to the
# module by tests/python/test_api.py.
import numpy as np
import numpy.typing as npt

from heavesim._heavesim import Data, Model

class FrameRenderer:
    def __init__(self, model: Model, width_px: int = 640, height_px: int = 360, camera: str = "side") -> None: ...
    def render(self, data: Data) -> npt.NDArray[np.uint8]: ...
    @property
    def width_px(self) -> int: ...
    @property
    def height_px(self) -> int: ...
