#!/bin/sh
# vm_data.sh BUILD - the scenario data the test VMs carry (build_initramfs.sh
# copies them in; test_vcan.sh reads them on a host with vcan): the vcan
# scenario's two logs made by towsim, and the configuration. Into BUILD/vm.
B=${1:-build}
mkdir -p "$B/vm"
"$B/bin/towsim" tests/vm/main.scn --config examples/sortie.ini --candump "$B/vm/main.log" || exit 1
"$B/bin/towsim" tests/vm/parted.scn --config examples/sortie.ini --candump "$B/vm/parted.log" || exit 1
cp examples/sortie.ini "$B/vm/test.ini"
