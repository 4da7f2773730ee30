#!/usr/bin/env python3
"""Regenerate the plant/sim rows of src/io/scenario_keys.c from the field
comments of src/plant/plant_params.h, src/plant/plant.h and src/sim/scenario.h
("meaning; range a..b", "0/1" for booleans). Run from the repository root
after a field is added or a range changes, then `make docs-keys`:

    python3 src/io/gen_scenario_keys.py && make docs-keys

With --check it only reports (exit 1) whether the file is out of date.
Only the text between the GENERATED ROWS markers is replaced."""
import re
import sys

UNITS = [('_m3ps', 'm^3/s'), ('_paps', 'Pa/s'), ('_per_rad', '1/rad'), ('_kgm2', 'kg m^2'), ('_kgpm3', 'kg/m^3'), ('_nspm', 'N s/m'),
         ('_ns2pm2', 'N s^2/m^2'), ('_pasm3', 'Pa s/m^3'), ('_m2pm', 'm^2/m'), ('_mppa', 'm/Pa'),
         ('_nmppa', 'N m/Pa'), ('_npm', 'N/m'), ('_mps2', 'm/s^2'), ('_mps', 'm/s'),
         ('_radps', 'rad/s'), ('_m3', 'm^3'), ('_m2', 'm^2'), ('_kg', 'kg'), ('_pa', 'Pa'),
         ('_nm', 'N m'), ('_n', 'N'), ('_rad', 'rad'), ('_s', 's'), ('_j', 'J'), ('_m', 'm'),
         ('_hz', 'Hz')]

SOURCES = [
    ('src/plant/plant_params.h', [
        ('airframe', 'plant.airframe', 'plant_airframe_params_t'),
        ('aero', 'plant.aero', 'plant_aero_params_t'),
        ('engine', 'plant.engine', 'plant_engine_params_t'),
        ('nose_strut', 'plant.nose_strut', 'plant_strut_params_t'),
        ('main_strut', 'plant.main_strut', 'plant_strut_params_t'),
        ('nose_wheel', 'plant.nose_wheel', 'plant_wheel_params_t'),
        ('main_wheel', 'plant.main_wheel', 'plant_wheel_params_t'),
        ('runway', 'plant.friction', 'plant_friction_params_t'),
        ('hydraulics', 'plant.hydraulics', 'plant_hydraulic_params_t'),
        ('brake', 'plant.brake', 'plant_brake_params_t'),
        ('environment', 'plant.env', 'plant_env_params_t')]),
    ('src/plant/plant.h', [('touchdown', 'initial', 'plant_initial_t')]),
    ('src/sim/scenario.h', [
        ('sim', 'sim', 'sim_config_t'), ('pedal', 'pedal', 'sim_pedal_t'),
        ('io', 'io', 'sim_io_t'), ('faults', 'faults', 'sim_faults_t'),
        ('faults', 'fault_params', 'sim_fault_params_t')]),
]

# Fields handled by hand-written rows (or not keys at all), and key renames.
SKIP = {'table_count', 'model'}
RENAME = {'mu_max_peak': 'mu_max', 'patch_mu_max_peak': 'patch_mu_max'}
# Ranges the comments state in words.
RANGE = {('pedal', 'fraction'): ('0', '1')}
FAULT_RANGE = ('-1', '1000')  # "< 0 = never" up to a long run
BOOLS = {('io', 'abs_switch')}


def unit(name):
    for suf, u in UNITS:
        if name.endswith(suf):
            return u
    return '-'


def rows_for(src, section, path, tname):
    m = re.search(r'typedef struct \w+ \{([^}]*)\} ' + tname + ';', src, re.S)
    if not m:
        sys.exit('struct %s not found' % tname)
    out = []
    pat = r'(double|int|\w+_t)\s+(\w+)(\[[^\]]*\])?;\s*/\*\s*(.*?)\s*\*/'
    for f in re.finditer(pat, m.group(1), re.S):
        typ, name, arr, com = f.groups()
        com = ' '.join(com.split())
        if arr or name in SKIP:
            continue
        rm = re.search(r'range\s+([-+0-9.e]+)\.\.([-+0-9.eA-Z_]+)', com)
        desc = re.sub(r';?\s*range\s+\S+', '', com)
        desc = re.sub(r';?\s*0/1', '', desc)
        desc = re.sub(r';?\s*default [^;]*?(?=( \(whole us\))?$)', '', desc).strip().rstrip(';').strip()
        desc = desc.replace('0..1 ', '') if (section, name) in RANGE else desc
        desc = re.sub(r'^1 = ', 'true = ', desc).replace('"', '\\"')
        desc = desc.replace('1 armed, 0 off', 'true armed, false off')
        if desc == 'rho':
            desc = 'air density rho'
        key = RENAME.get(name, name)
        off = 'offsetof(scenario_file_t, sc.%s.%s)' % (path, name)
        is_bool = ('0/1' in com or name.endswith('_enabled') or (section, name) in BOOLS
                   or name in ('on_ground', 'wheels_spun_up', 'axial_projection', 'before_touchdown'))
        if typ == 'int' and is_bool:
            out.append('    KB("%s", "%s", %s, "%s"),' % (section, key, off, desc))
            continue
        if (section, name) in RANGE:
            lo, hi = RANGE[(section, name)]
        elif path == 'faults':  # the onsets; their magnitudes state a range
            lo, hi = FAULT_RANGE
        elif rm:
            lo, hi = rm.groups()
        else:
            sys.exit('no range for [%s] %s: %s' % (section, name, com))
        macro = 'KD' if typ == 'double' else 'KI' if typ == 'int' else None
        if macro is None:
            print('skipped [%s] %s (type %s): needs a hand-written row' % (section, name, typ),
                  file=sys.stderr)
            continue
        out.append('    %s("%s", "%s", %s, "%s", %s, %s, "%s"),'
                   % (macro, section, key, off, unit(name), lo, hi, desc))
    return out


def main():
    rows = []
    for header, structs in SOURCES:
        src = open(header).read()
        for section, path, tname in structs:
            rows += rows_for(src, section, path, tname)
    target = 'src/io/scenario_keys.c'
    text = open(target).read()
    begin = '    /* BEGIN GENERATED ROWS (src/io/gen_scenario_keys.py) */\n'
    end = '    /* END GENERATED ROWS */\n'
    a = text.index(begin) + len(begin)
    b = text.index(end)
    new = text[:a] + '\n'.join(rows) + '\n' + text[b:]
    if '--check' in sys.argv[1:]:
        if new != text:
            sys.exit('%s is out of date with the plant/sim headers: run '
                     'python3 src/io/gen_scenario_keys.py && make docs-keys' % target)
        return
    open(target, 'w').write(new)


main()
