#!/usr/bin/env python3
"""Where two wasm files' bytes go, by group of crates (docs/perf.md, "The WebGPU build's bytes").

    python3 tests/bench/wasm-bytes.py A.wasm B.wasm

Both must keep their function names (the `profiling` profile, before or after wasm-bindgen). Each
function body counts to the crate its name starts with (for `<T as krate::Trait>::f`, the trait's
crate; monomorphised `core` generics count as `core`); the data segments are split into the
embedded fonts (rotlab's and egui's default ones, found byte for byte) and the rest. Printed per
group: the raw bytes, and the group's bytes gzip -9'd on their own (their sum is within a few per
cent of the whole file's gzip size). wasm-bindgen's descriptor functions, which wasm-bindgen removes,
are left out.
"""
import collections
import glob
import gzip
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
FONTS = glob.glob(os.path.join(HERE, '../../assets/fonts/*.ttf')) + glob.glob(
    os.path.expanduser('~/.cargo/registry/src/*/epaint_default_fonts-0.37.0/fonts/*.ttf'))

GROUPS = [
    ('std, core, alloc, hashbrown (incl. generic code monomorphised for every crate)',
     'core alloc std hashbrown compiler_builtins dlmalloc __rustc foldhash ahash smallvec'),
    ("egui's text stack: harfrust, skrifa, read-fonts, vello_cpu/common, fearless_simd, kurbo, peniko",
     'harfrust skrifa read_fonts vello_cpu vello_common fearless_simd kurbo peniko color font_types '
     'unicode_segmentation bytemuck core_maths libm'),
    ('egui, epaint, emath, ecolor, eframe, egui-wgpu',
     'egui epaint emath ecolor eframe egui_wgpu accesskit type_map parking_lot parking_lot_core '
     'nohash_hasher web_time'),
    ("eframe's PNG encoder (copying an image): image, png, fdeflate, flate2, miniz_oxide",
     'image png fdeflate flate2 miniz_oxide crc32fast adler2 simd_adler32'),
    ('wgpu (WebGPU backend), wgpu-types', 'wgpu wgpu_types'),
    ('wasm-bindgen, js-sys, web-sys, the exported functions',
     'wasm_bindgen js_sys web_sys wasm_bindgen_futures EXPORTS'),
    ('serde_json, serde, zmij (float printing)', 'serde_json serde_core serde zmij itoa ryu'),
    ('rotlab_app, rotlab_core, glam, log', 'rotlab_app rotlab_core glam log'),
]
ESCAPES = {'$LT$': '<', '$GT$': '>', '$u20$': ' ', '$RF$': '&', '$C$': ',', '$u7b$': '{',
           '$u7d$': '}', '$BP$': '*', '$u27$': "'", '$LP$': '(', '$RP$': ')', '$u5b$': '[',
           '$u5d$': ']', '$u3b$': ';', '$u2b$': '+', '$u22$': '"', '$u7e$': '~', '$SP$': '@'}
IDENT = r'([A-Za-z_][A-Za-z0-9_]*)'


def demangle(name):
    """Legacy (`_ZN…E`) Rust symbols to `a::b::c`; anything else as it is."""
    if not name.startswith('_ZN'):
        return name
    i, parts = 3, []
    while i < len(name) and name[i].isdigit():
        j = i
        while name[j].isdigit():
            j += 1
        n = int(name[i:j])
        parts.append(name[j:j + n])
        i = j + n
    out = []
    for p in parts:
        p = p[1:] if p.startswith('_$') else p
        for k, v in ESCAPES.items():
            p = p.replace(k, v)
        out.append(p.replace('..', '::'))
    return '::'.join(out)


def crate_of(name):
    if name.startswith('_R'):  # v0 symbols (the precompiled std): the first crate named
        m = re.search(r'C[sv]?[0-9A-Za-z]*_(\d+)' + IDENT, name) or re.search(r'C(\d+)' + IDENT, name)
        if m:
            return m.group(2)[:int(m.group(1))]
    if '__wbindgen_describe' in name:
        return 'DESCRIBE'
    n = re.sub(r'\[[0-9a-f]{16}\]', '', demangle(name))
    if re.match(r'(webhandle|hellohandle)_|__wbg|__wbindgen|__externref', n):
        return 'EXPORTS'
    if n.startswith('<'):
        depth = 0
        for i, c in enumerate(n):
            depth += (c == '<') - (c == '>')
            if depth == 1 and n.startswith(' as ', i):
                m = re.match(IDENT + '::', n[i + 4:])
                if m:
                    return m.group(1)
                break
        m = re.match(r'<&?(?:mut )?(?:dyn )?' + IDENT + '::', n)
        return m.group(1) if m else 'other'
    m = re.match(IDENT + '::', n)
    return m.group(1) if m else 'other'


def leb(b, i):
    r = s = 0
    while True:
        x = b[i]
        i += 1
        r |= (x & 0x7F) << s
        s += 7
        if x < 0x80:
            return r, i


def parse(path):
    """(function bodies by crate, the data segments' bytes)."""
    b = open(path, 'rb').read()
    i, imports, bodies, names, data = 8, 0, [], {}, bytearray()
    while i < len(b):
        sid = b[i]
        size, i = leb(b, i + 1)
        s, i = b[i:i + size], i + size
        if sid == 2:  # imports: function imports take the first function indices
            cnt, j = leb(s, 0)
            for _ in range(cnt):
                for _ in range(2):
                    n, j = leb(s, j)
                    j += n
                kind, j = s[j], j + 1
                if kind == 0:
                    imports += 1
                    _, j = leb(s, j)
                elif kind in (1, 2):
                    j += kind == 1
                    flags, j = leb(s, j)
                    _, j = leb(s, j)
                    if flags & 1:
                        _, j = leb(s, j)
                elif kind == 3:
                    j += 2
                elif kind == 4:
                    _, j = leb(s, j + 1)
        elif sid == 10:
            cnt, j = leb(s, 0)
            for _ in range(cnt):
                n, j = leb(s, j)
                bodies.append(s[j:j + n])
                j += n
        elif sid == 11:
            data += s
        elif sid == 0:
            n, j = leb(s, 0)
            if s[j:j + n] == b'name':
                j += n
                while j < len(s):
                    sub = s[j]
                    size, j = leb(s, j + 1)
                    if sub == 1:
                        cnt, k = leb(s, j)
                        for _ in range(cnt):
                            idx, k = leb(s, k)
                            n, k = leb(s, k)
                            names[idx] = s[k:k + n].decode('utf-8', 'replace')
                            k += n
                    j += size
    by_crate = collections.defaultdict(bytearray)
    for k, body in enumerate(bodies):
        by_crate[crate_of(names.get(imports + k, ''))] += body
    return by_crate, bytes(data)


def groups(path):
    by_crate, data = parse(path)
    by_crate.pop('DESCRIBE', None)
    out = collections.defaultdict(bytearray)
    for f in FONTS:
        font = open(f, 'rb').read()
        i = data.find(font)
        if i >= 0:
            out['the embedded fonts'] += font
            data = data[:i] + data[i + len(font):]
    out['other data: strings, tables, vtables'] += data
    for crate, body in by_crate.items():
        name = next((g for g, crates in GROUPS if crate in crates.split()), 'other crates and unnamed code')
        out[name] += body
    return out


def main():
    a, b = groups(sys.argv[1]), groups(sys.argv[2])
    order = [g for g, _ in GROUPS[:2]] + ['the embedded fonts', 'other data: strings, tables, vtables']
    order += [g for g, _ in GROUPS[2:]] + ['other crates and unnamed code']
    gz = lambda x: len(gzip.compress(bytes(x), 9))
    names = [os.path.basename(p) for p in sys.argv[1:3]]
    print(f'| what | {names[0]}: bytes | gzip | {names[1]}: bytes | gzip | difference, gzip |')
    print('|---|---:|---:|---:|---:|---:|')
    total = [0, 0, 0, 0]
    for g in order:
        row = [len(a[g]), gz(a[g]), len(b[g]), gz(b[g])]
        total = [t + r for t, r in zip(total, row)]
        print(f'| {g} | {row[0]:,} | {row[1]:,} | {row[2]:,} | {row[3]:,} | {row[1] - row[3]:+,} |')
    print(f'| sum | {total[0]:,} | {total[1]:,} | {total[2]:,} | {total[3]:,} | {total[1] - total[3]:+,} |')


if __name__ == '__main__':
    main()
