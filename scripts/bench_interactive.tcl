# The GUI's interactive view, measured (scripts/bench.sh session, under Xvfb):
# the latency from a drag event in the image window to the coarse frame shown,
# and from the release to the full frame, on neghip at 512x512 through 1 and 4
# ranks. Medians of REPEATS drags; appends rows to OUT_CSV.
#   wish bench_interactive.tcl HOST:PORT TOKEN_FILE DATA_DIR SOURCE_DIR OUT_CSV ?REPEATS?
lassign $argv where tokenfile data source csv repeats
if {$repeats eq ""} { set repeats 15 }
lassign [split $where :] host port
lappend auto_path [file join $source build lib]
source [file join $source build lib pvrsh gui.tcl]
proc bgerror {message} { puts stderr "bench_interactive: $message\n$::errorInfo"; exit 1 }

proc median {values} { lindex [lsort -real $values] [expr {[llength $values] / 2}] }
proc wait_until {condition} {
    set deadline [expr {[clock milliseconds] + 60000}]
    while {![uplevel #0 [list expr $condition]] && [clock milliseconds] < $deadline} { after 1; update }
}

::pvrgui::build -host $host -port $port -tokenfile $tokenfile -dataset [file join $data volumes neghip.slc]
set ::pvrgui::v(width) 512
set ::pvrgui::v(height) 512
set ::pvrgui::v(frames) 1
update
set rows {}
foreach nodes [expr {[info exists ::env(BENCH_NODES)] ? $::env(BENCH_NODES) : {1 4}}] {
    set ::pvrgui::v(nodes) $nodes
    .cluster.f.lines delete 1.0 end
    # No cluster lines: the default layout for that many ranks (master, renderers, collector).
    set ::pvrgui::v(settings_sent) 0
    ::pvrgui::render
    wait_until {!$::pvrgui::v(busy)}
    set coarse {}
    set full {}
    for {set r 0} {$r < $repeats} {incr r} {
        event generate .image.l <ButtonPress-1> -x 256 -y 256
        set n [llength $::pvrgui::v(frame_sizes)]
        set t0 [clock microseconds]
        event generate .image.l <B1-Motion> -x [expr {266 + $r % 3}] -y 259
        wait_until {[llength $::pvrgui::v(frame_sizes)] > $n}
        lappend coarse [expr {([clock microseconds] - $t0) / 1e3}]
        set shown [lindex $::pvrgui::v(frame_sizes) end]
        wait_until {!$::pvrgui::v(view_busy)}
        set n [llength $::pvrgui::v(frame_sizes)]
        set t0 [clock microseconds]
        event generate .image.l <ButtonRelease-1> -x 266 -y 259
        wait_until {[llength $::pvrgui::v(frame_sizes)] > $n && [lindex $::pvrgui::v(frame_sizes) end] eq "512x512"}
        lappend full [expr {([clock microseconds] - $t0) / 1e3}]
        wait_until {!$::pvrgui::v(view_busy)}
    }
    lappend rows "drag_to_coarse_frame,neghip,$shown,$nodes,[format %.1f [median $coarse]]"
    lappend rows "release_to_full_frame,neghip,512x512,$nodes,[format %.1f [median $full]]"
    puts stderr "bench: nodes $nodes coarse $coarse full $full"
}
set f [open $csv w]
puts $f "measure,dataset,frame,nodes,median_milliseconds"
foreach r $rows { puts $f $r }
close $f
foreach r $rows { puts $r }
exit 0
