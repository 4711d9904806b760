# The dissertation's Figure 42, adapted to a local pvrd: an image window, a
# callback that keeps performance bookkeeping, and a set of PVR commands.
#
#   pvrsh figure42.tcl ?HOST:PORT? ?DATASET? ?TF?
#
# (defaults: 127.0.0.1:7470, ../shared/data/volumes/neghip.slc, data/tf/neghip.tf)
set here [file dirname [file normalize [info script]]]
set root [file dirname [file dirname $here]]
lassign $argv where dataset tf
if {$where eq ""} { set where 127.0.0.1:7470 }
if {$dataset eq ""} { set dataset [file join [file dirname $root] shared data volumes neghip.slc] }
if {$tf eq ""} { set tf [file join $root data tf neghip.tf] }

if {[info exists tk_version]} {
    toplevel .rgb                            ;# Tcl/Tk stuff - creates the windows
    image create photo rgb_p
    label .rgb.p -image rgb_p
    pack .rgb.p
}
set times {}
proc imgCallback {session frame width height} {  ;# bookkeeps arrival times
    lappend ::times [clock milliseconds]
}

pvr_session :brain                           ;# creates a session called "brain"
if {[info exists tk_version]} { :brain image window rgb_p }  ;# specifies the image window
:brain image callback imgCallback            ;# imgCallback is called per arriving image
:brain image dir ./figure42                  ;# where to place images
:brain open $where                           ;# opens a connection (nodes from ~/.pvrshrc)
:brain set -dataset $dataset -tf $tf         ;# specifies the dataset
:brain set -cluster r,2 -group 0,1           ;# 2 rendering clusters of 2 ranks in 2 groups
:brain set -cluster c -group 0,1             ;# a compositing cluster for each group
:brain set -imagesz 512,512                  ;# specifies the image size
:brain render rotation 0,1,0 15,59:45        ;# 45 images from 15 towards 59 degrees about y
:brain wait
set intervals {}
foreach a [lrange $times 0 end-1] b [lrange $times 1 end] { lappend intervals [expr {$b - $a}] }
puts "figure42: [llength $times] images in ./figure42; arrival intervals (ms): $intervals"
puts "figure42: memory per cluster: [:brain performance memory cluster]"
puts "figure42: compositing latency: [:brain performance comp cluster latency]"
:brain close
if {[info exists tk_version]} { exit }
