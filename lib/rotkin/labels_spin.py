"""The words of notebook 03's three figures, in English and Japanese (catalog entries).

:mod:`rotkin.spinfigures` (the three frames, ω_rel carried round by the turning boat, and
the propeller shaft's spin vector seen from above) looks these up with
:func:`rotkin.text.say` when it draws, so after ``rotkin.use_language("ja")`` its titles,
legends and labels are Japanese. Keys start with ``spin.``. The texts are
:meth:`str.format` templates: mathtext's braces are written doubled.

The Japanese follows notebook 03's prose: 静止座標系, 回転座標, ロータ (the body on the
shaft: a propeller is no wheel), プロペラシャフト, 回転ベクトル.
"""

from __future__ import annotations

from .text import register, say

__all__ = ["say"]

# fmt: off
register({
    # notebook 03: rotkin.spinfigures.three_frames
    "spin.boat": {"en": "boat: frame turning with $\\vec\\Omega$",
                  "ja": "船：$\\vec\\Omega$ で回る座標系"},
    "spin.rotor": {"en": "rotor: turning with $\\vec\\omega_{{rel}}$ on the boat",
                   "ja": "ロータ：船の上で $\\vec\\omega_{{rel}}$ で回る"},
    "spin.fixed": {"en": "fixed frame $X, Y, Z$", "ja": "静止座標系 $X, Y, Z$"},
    "spin.frames title": {
        "en": "Three frames: fixed; the boat, turning with $\\Omega$;\n"
              "the rotor, turning on the boat with $\\omega_{{rel}}$ about its $\\hat i$",
        "ja": "三つの座標系：静止座標系、$\\Omega$ で回る船、\n"
              "船の上でその $\\hat i$ のまわりに $\\omega_{{rel}}$ で回るロータ"},
    # notebook 03: rotkin.spinfigures.carried_round
    "spin.after dt": {"en": "$\\vec\\omega_{{rel}}$ after $dt$",
                      "ja": "$dt$ 後の $\\vec\\omega_{{rel}}$"},
    "spin.carried title": {
        "en": "The boat carries $\\omega_{{rel}}$ round: in $dt$ its tip moves by\n"
              "$\\Omega\\times\\omega_{{rel}}\\,dt$ (dotted: the circle it runs on)",
        "ja": "船が $\\omega_{{rel}}$ をいっしょに回す：$dt$ のあいだに\n"
              "その先端は $\\Omega\\times\\omega_{{rel}}\\,dt$ だけ動く（点線は先端が描く円）"},
    # notebook 03: rotkin.spinfigures.spin_from_above
    "spin.alpha": {"en": "$\\vec\\alpha = \\vec\\Omega\\times\\vec\\omega_{{rel}}$\n"
                         "{alpha:.1f} rad/s² (1 s of it)",
                   "ja": "$\\vec\\alpha = \\vec\\Omega\\times\\vec\\omega_{{rel}}$\n"
                         "{alpha:.1f} rad/s²（1 秒分）"},
    "spin.times": {"en": "$\\vec\\omega_{{rel}}$ at t = 0, 1, …, {last} s ({spin:.0f} rad/s)",
                   "ja": "t = 0, 1, …, {last} s での $\\vec\\omega_{{rel}}$（{spin:.0f} rad/s）"},
    "spin.Omega": {"en": "$\\vec\\Omega$: {deg:.0f}°/s, out of the page",
                   "ja": "$\\vec\\Omega$：{deg:.0f}°/s、紙面から手前向き"},
    "spin.above title": {
        "en": "Propeller shaft on the turning boat, from above: no rate\n"
              "changes, yet the spin vector's tip moves sideways",
        "ja": "旋回する船の上のプロペラシャフトを上から見る：\n"
              "角速度の大きさは変わらないのに、回転ベクトルの先端は横へ動く"},
})
# fmt: on
