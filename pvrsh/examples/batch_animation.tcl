# A batch animation: renders a rotation through pvrd into a directory of PNGs
# and prints the pipeline's timing. scripts/demo.sh runs it on the project's
# own dataset; any volume works.
#
#   pvrsh batch_animation.tcl HOST:PORT DATASET TF OUTDIR ?NODES? ?FRAMES?
#
# The token is read from ~/.pvr/token unless $PVR_TOKEN_FILE names another (every session does so).
if {[llength $argv] < 4} {
    puts stderr "usage: pvrsh batch_animation.tcl HOST:PORT DATASET TF OUTDIR ?NODES? ?FRAMES?"
    exit 2
}
lassign $argv where dataset tf outdir nodes frames
if {$nodes eq ""} { set nodes 6 }
if {$frames eq ""} { set frames 36 }

# A progress line on a terminal only.
set tty [expr {![catch {exec test -t 2 2>@stderr}]}]
proc progress {session frame width height} {
    global frames tty
    if {!$tty} return
    puts -nonewline stderr [format "\rpvrsh: frame %d of %d (%dx%d)" [expr {$frame + 1}] $frames $width $height]
    flush stderr
}

pvr_session :anim
:anim image dir $outdir frame%03d.png
:anim image callback progress
:anim open $where
:anim set -dataset $dataset -tf $tf -imagesz 512,512 -nodes $nodes
:anim set -shading phong -zoom 1.4
:anim render rotate 0.3,1,0.1 0,360:$frames
:anim wait
if {$tty} { puts stderr "" }
set result [::pvr::result :anim]
puts [format "pvrsh: %d frames in %s; first after %.3f s, then every %.3f s (median); RLE ratio %.1f" \
    $frames $outdir [dict get $result timing first_frame_latency_seconds] \
    [dict get $result timing steady_frame_seconds] [dict get $result timing rle_ratio]]
:anim close
