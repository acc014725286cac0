#!/usr/bin/env python3
"""Turns ompl_benchmark_statistics databases into a markdown table and PNG plots.

usage: report.py DB [DB ...] --out-md results.md --out-dir images/

For each experiment in each database: one table row per planner configuration with success %, median and mean
time (s), and the medians of nodes, manipulation paths, regrasps and path length over the solved runs; a box plot
of the time and a bar chart of the success rate per planner.
"""
import argparse
import os
import sqlite3
import statistics

def columns(c, table):
    c.execute('PRAGMA table_info(%s)' % table)
    return [r[1] for r in c.fetchall()]

def med(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else float('nan')

def mean(xs):
    xs = [x for x in xs if x is not None]
    return statistics.mean(xs) if xs else float('nan')

def fmt(x, digits=3):
    if x != x:  # NaN
        return '-'
    if abs(x - round(x)) < 1e-9 and abs(x) >= 1:
        return str(int(round(x)))
    return ('%.' + str(digits) + 'g') % x

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('dbs', nargs='+')
    ap.add_argument('--out-md', required=True)
    ap.add_argument('--out-dir', required=True)
    args = ap.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        plt = None
        print('matplotlib not available: no plots (apt-get install python3-matplotlib)')

    lines = []
    for db in args.dbs:
        conn = sqlite3.connect(db)
        c = conn.cursor()
        runcols = columns(c, 'runs')
        c.execute('SELECT id, name, cpuinfo, hostname, timelimit, runcount, version, date FROM experiments')
        for expid, expname, cpuinfo, host, timelimit, runcount, version, date in c.fetchall():
            cpu = ''
            for l in (cpuinfo or '').splitlines():
                if 'model name' in l.lower() or l.lower().startswith('model name'):
                    cpu = l.split(':', 1)[-1].strip()
                    break
            lines.append('### %s\n' % expname)
            lines.append('%s, %s runs per planner, %g s limit per run, CPU: %s, %s, %s\n' %
                         (version, runcount, timelimit, cpu or 'unknown', host, date))
            lines.append('| planner | success % | median time (s) | mean time (s) | nodes | manipulation paths | regrasps | path length |')
            lines.append('|---|---|---|---|---|---|---|---|')
            c.execute('SELECT id, name FROM plannerConfigs WHERE id IN '
                      '(SELECT DISTINCT plannerid FROM runs WHERE experimentid = ?) ORDER BY id', (expid,))
            planners = c.fetchall()
            times, succ, names = [], [], []
            for pid, pname in planners:
                want = ['solved', 'time', 'nodes', 'manipulation_paths', 'regrasps', 'solution_length']
                sel = ', '.join(w if w in runcols else 'NULL' for w in want)
                c.execute('SELECT %s FROM runs WHERE experimentid = ? AND plannerid = ?' % sel, (expid, pid))
                rows = c.fetchall()
                if not rows:
                    continue
                solved = [r for r in rows if r[0]]
                rate = 100.0 * len(solved) / len(rows)
                t_all = [r[1] for r in rows]
                short = pname.replace('geometric_', '')
                lines.append('| %s | %.0f | %s | %s | %s | %s | %s | %s |' % (
                    short, rate, fmt(med(t_all)), fmt(mean(t_all)),
                    fmt(med([r[2] for r in solved])), fmt(med([r[3] for r in solved])),
                    fmt(med([r[4] for r in solved])), fmt(med([r[5] for r in solved]))))
                times.append(t_all)
                succ.append(rate)
                names.append(short)
            lines.append('')
            if plt is not None and names:
                stem = os.path.join(args.out_dir, expname.replace(' ', '_'))
                fig, ax = plt.subplots(figsize=(max(6, 1.2 * len(names)), 4))
                ax.boxplot(times, labels=names)
                ax.set_ylabel('time (s)')
                ax.set_yscale('log')
                ax.set_title('%s: planning time (%s)' % (expname, cpu or 'unknown CPU'), fontsize=9)
                plt.setp(ax.get_xticklabels(), rotation=30, ha='right', fontsize=8)
                fig.tight_layout()
                fig.savefig(stem + '_time.png', dpi=110)
                plt.close(fig)
                fig, ax = plt.subplots(figsize=(max(6, 1.2 * len(names)), 3.5))
                ax.bar(range(len(names)), succ)
                ax.set_xticks(range(len(names)))
                ax.set_xticklabels(names, rotation=30, ha='right', fontsize=8)
                ax.set_ylabel('success (%)')
                ax.set_ylim(0, 105)
                ax.set_title('%s: success rate' % expname, fontsize=9)
                fig.tight_layout()
                fig.savefig(stem + '_success.png', dpi=110)
                plt.close(fig)
                lines.append('![%s time](%s) ![%s success](%s)\n' % (
                    expname, os.path.relpath(stem + '_time.png', os.path.dirname(os.path.abspath(args.out_md))),
                    expname, os.path.relpath(stem + '_success.png', os.path.dirname(os.path.abspath(args.out_md)))))
        conn.close()
    with open(args.out_md, 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('wrote', args.out_md)

if __name__ == '__main__':
    main()
