"""Helpers shared by the tests: one place for the things several test modules need."""

from __future__ import annotations

import ctypes

import tunica


class Laws:
    """The plugin's contact models and wlc law through its C interface, by model name."""

    def __init__(self):
        lib = ctypes.CDLL(str(tunica.plugin_path().with_name("libtunicalaws.so")))
        dbl, ptr = ctypes.c_double, ctypes.POINTER(ctypes.c_double)
        lib.tunica_contact.restype = ctypes.c_int
        lib.tunica_contact.argtypes = [ctypes.c_char_p, dbl, dbl, dbl, ptr, ctypes.c_int, dbl,
                                       dbl, ctypes.c_int, ptr, ptr]
        lib.tunica_wlc.restype = ctypes.c_int
        lib.tunica_wlc.argtypes = [dbl] * 4 + [ptr] * 2
        lib.tunica_model_name.restype = ctypes.c_char_p
        lib.tunica_model_param.restype = ctypes.c_char_p
        self.lib = lib

    def models(self) -> dict[str, list[str]]:
        """{model name: parameter names} from the registry"""
        lib = self.lib
        return {lib.tunica_model_name(m).decode(): [lib.tunica_model_param(m, k).decode()
                                                    for k in range(lib.tunica_model_nparam(m))]
                for m in range(lib.tunica_model_count())}

    def __call__(self, model, x, ri, rj, *params, cut=1.0, tguard=0.9, was=0):
        f, u = ctypes.c_double(), ctypes.c_double()
        p = (ctypes.c_double * len(params))(*params)
        flags = self.lib.tunica_contact(model.encode(), x, ri, rj, p, len(params), cut, tguard,
                                        was, ctypes.byref(f), ctypes.byref(u))
        assert flags >= 0, f"model {model} with {len(params)} parameters refused"
        return f.value, u.value

    def wlc(self, x, lmax, kbt, zcont):
        f, u = ctypes.c_double(), ctypes.c_double()
        self.lib.tunica_wlc(x, lmax, kbt, zcont, ctypes.byref(f), ctypes.byref(u))
        return f.value, u.value
