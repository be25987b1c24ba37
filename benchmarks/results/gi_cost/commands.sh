# the scripts that ran the measurements (/tmp/gi_cost/*.sh), in order; the trees:
#   git -C /work/main archive 412195b^ | tar -x -C /tmp/prtar_nogi    # 3b6fed4
#   git -C /work/main archive 51b6fa8 | tar -x -C /tmp/prtar_before
#   git -C /work/main archive HEAD | tar -x -C /tmp/prtar_after       # 96c6027
# aggregated into precompute.json, light_update.json, ar_loop.json here
#!/bin/bash
cd /work/main
for i in 1 2 3; do
  for t in before after; do
    echo "== $t $i $(date +%T) $(uptime)"
    PYTHONPATH=/tmp/prtar_$t/src .venv/bin/python benchmarks/bench_precompute.py --cases bunny --repeats 3 --out /tmp/gi_cost/precompute_${t}_$i.json
    echo "== end $(uptime)"
  done
done
#!/bin/bash
cd /work/main
while kill -0 5050 2>/dev/null; do sleep 2; done
for i in 1 2 3; do
  for t in nogi after; do
    [ $t = after ] && [ $i = 3 ] && break
    n=$i; [ $t = after ] && n=$((i+3))
    echo "== $t $n $(date +%T) $(uptime)"
    PYTHONPATH=/tmp/prtar_$t/src .venv/bin/python benchmarks/bench_precompute.py --cases bunny --repeats 3 --out /tmp/gi_cost/precompute_${t}_$n.json
    echo "== end $(uptime)"
  done
done
#!/bin/bash
cd /work/main
while pgrep -f precompute2.sh >/dev/null; do sleep 2; done
echo "== light $(date +%T) $(uptime)"
PYTHONPATH=/tmp/prtar_after/src .venv/bin/python benchmarks/bench_light_update.py --floor-albedo 0.5 --lights city --out /tmp/gi_cost/light_update.json
echo "== end $(uptime)"
for i in 1 2 3; do
  for a in auto 0; do
    echo "== ar $a $i $(date +%T) $(uptime)"
    PYTHONPATH=/tmp/prtar_after/src .venv/bin/python benchmarks/bench_ar_loop.py --inputs /tmp/gi_cost/ar_inputs --variants preset --passes 2 --floor-albedo $a --json /tmp/gi_cost/ar_loop_${a}_$i.json
    echo "== end $(uptime)"
  done
done
#!/bin/bash
cd /work/main
while pgrep -f gi_cost/rest.sh >/dev/null; do sleep 2; done
for i in 4 5; do
  for a in auto 0; do
    echo "== ar $a $i $(date +%T) $(uptime)"
    PYTHONPATH=/tmp/prtar_after/src .venv/bin/python benchmarks/bench_ar_loop.py --inputs /tmp/gi_cost/ar_inputs --variants preset --passes 2 --floor-albedo $a --json /tmp/gi_cost/ar_loop_${a}_$i.json
    echo "== end $(uptime)"
  done
done
echo "== light 2 $(date +%T) $(uptime)"
PYTHONPATH=/tmp/prtar_after/src .venv/bin/python benchmarks/bench_light_update.py --floor-albedo 0.5 --lights city --out /tmp/gi_cost/light_update_2.json
echo "== end $(uptime)"
#!/bin/bash
cd /work/main
for i in 6 7 8; do
  for a in auto 0; do
    echo "== ar $a $i $(date +%T) $(uptime)"
    PYTHONPATH=/tmp/prtar_after/src .venv/bin/python benchmarks/bench_ar_loop.py --inputs /tmp/gi_cost/ar_inputs --variants preset --passes 2 --floor-albedo $a --json /tmp/gi_cost/ar_loop_${a}_$i.json
    echo "== end $(uptime)"
  done
done
echo "== light 3 $(date +%T) $(uptime)"
PYTHONPATH=/tmp/prtar_after/src .venv/bin/python benchmarks/bench_light_update.py --floor-albedo 0.5 --lights city --out /tmp/gi_cost/light_update_3.json
echo "== end $(uptime)"
for x in before_4 nogi_4 after_6; do
  t=${x%_*}
  echo "== $x $(date +%T) $(uptime)"
  PYTHONPATH=/tmp/prtar_$t/src .venv/bin/python benchmarks/bench_precompute.py --cases bunny --repeats 3 --out /tmp/gi_cost/precompute_$x.json
  echo "== end $(uptime)"
done
#!/bin/bash
cd /work/main
while pgrep -f gi_cost/rest3.sh >/dev/null; do sleep 2; done
for i in 9 10 11 12; do
  for a in auto 0; do
    echo "== ar $a $i $(date +%T) $(uptime)"
    PYTHONPATH=/tmp/prtar_after/src .venv/bin/python benchmarks/bench_ar_loop.py --inputs /tmp/gi_cost/ar_inputs --variants preset --passes 2 --floor-albedo $a --json /tmp/gi_cost/ar_loop_${a}_$i.json
    echo "== end $(uptime)"
  done
done
#!/bin/bash
cd /work/main
while pgrep -f gi_cost/rest4.sh >/dev/null; do sleep 2; done
for x in after_7 nogi_5 before_5 before_6 nogi_6 after_8; do
  t=${x%_*}
  echo "== $x $(date +%T) $(uptime)"
  PYTHONPATH=/tmp/prtar_$t/src .venv/bin/python benchmarks/bench_precompute.py --cases bunny --repeats 3 --out /tmp/gi_cost/precompute_$x.json
  echo "== end $(uptime)"
done
