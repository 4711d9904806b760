# Two sessions at once on one pvrd, each with its own dataset and renderer;
# images of both arrive interleaved while this script waits.
#
#   pvrsh two_sessions.tcl HOST:PORT DATASET_A TF_A DATASET_B TF_B
if {[llength $argv] != 5} {
    puts stderr "usage: pvrsh two_sessions.tcl HOST:PORT DATASET_A TF_A DATASET_B TF_B"
    exit 2
}
lassign $argv where a tf_a b tf_b
proc arrived {session frame width height} { puts "$session: frame $frame" }
foreach {name dataset tf nodes} [list :left $a $tf_a 4 :right $b $tf_b 1] {
    pvr_session $name
    $name image dir ./two_sessions/[string trimleft $name :] frame%03d.png
    $name image callback arrived
    $name open $where
    $name set -dataset $dataset -tf $tf -imagesz 256,256 -nodes $nodes
    $name render rotate 0,1,0 0,360:12
}
:left wait
:right wait
puts "two_sessions: both done; frames in ./two_sessions/left and ./two_sessions/right"
