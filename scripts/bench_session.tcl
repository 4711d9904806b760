# The session benchmark (scripts/bench.sh session): round-trip latency of a
# STATUS request and of a 1-frame render, image throughput from the collector
# to pvrsh for 512x512 frames with and without RLE, and the RLE ratio on real
# frames, and `:s tin` against `pvr tin` (the protocol's overhead on a TIN).
# Writes CSV to OUT_CSV (and OUT_CSV's _tin.csv); every figure is a median of repeats.
#   pvrsh -nogui bench_session.tcl HOST:PORT DATA_DIR SOURCE_DIR OUT_CSV ?REPEATS?
lassign $argv where data source csv repeats
if {$repeats eq ""} { set repeats 5 }
set neghip [file join $data volumes neghip.slc]
set neghip_tf [file join $source data tf neghip.tf]
set blobs_tf [file join $source data tf blobs.tf]

proc median {values} {
    set s [lsort -real $values]
    return [lindex $s [expr {[llength $s] / 2}]]
}

pvr_session :b
if {[info exists env(PVR_TOKEN_FILE)]} { :b configure -tokenfile $env(PVR_TOKEN_FILE) }
:b open $where

set rows {}
proc row {args} { lappend ::rows [join $args ,]; puts stderr "bench: [join $args ,]" }

# 1. A STATUS request: the protocol's own round trip through pvrd.
set t {}
for {set i 0} {$i < 50} {incr i} {
    set t0 [clock microseconds]
    :b list status
    lappend t [expr {([clock microseconds] - $t0) / 1e6}]
}
row status_round_trip - - - - 1 [format %.6f [median $t]] - - -

# 2. A 1-frame render request, from `render` to the last byte (the renderer is warm).
foreach {nodes label} {1 "1 rank" 3 "3-rank pipeline"} {
    :b set -dataset gen:blobs:32 -tf $blobs_tf -imagesz 64,64 -nodes $nodes -encoding rle
    :b render rotate 0,1,0 0,10:1
    :b wait
    set t {}
    for {set i 0} {$i < [expr {$repeats * 4}]} {incr i} {
        set t0 [clock microseconds]
        :b render rotate 0,1,0 0,10:1
        :b wait
        lappend t [expr {([clock microseconds] - $t0) / 1e6}]
    }
    row render_round_trip gen:blobs:32 64x64 rle $nodes 1 [format %.6f [median $t]] - - -
}

# 2b. A 1-frame request when only the view changes (the ranks keep their data:
# Reframe) against one that configures and loads again (a setting changed),
# gen:blobs:256 at 256x256 through a 4-rank pipeline, interleaved.
:b set -dataset gen:blobs:256 -tf $blobs_tf -imagesz 256,256 -nodes 4 -encoding rle -step 0.5
:b render rotate 0,1,0 0,0:1
:b wait
set kept {}
set again {}
for {set i 0} {$i < $repeats} {incr i} {
    set t0 [clock microseconds]
    :b render rotate 0,1,0 $i,$i:1
    :b wait
    lappend kept [expr {([clock microseconds] - $t0) / 1e6}]
    :b set -step [expr {$i % 2 ? 0.5 : 0.501}]  ;# a changed setting: Configure and Load again
    set t0 [clock microseconds]
    :b render rotate 0,1,0 $i,$i:1
    :b wait
    lappend again [expr {([clock microseconds] - $t0) / 1e6}]
}
row render_view_change_state_kept gen:blobs:256 256x256 rle 4 1 [format %.6f [median $kept]] - - -
row render_reconfigured gen:blobs:256 256x256 rle 4 1 [format %.6f [median $again]] - - -

# 3. Throughput of 512x512 frames, RLE vs raw, on a cheap dataset (so transport
# shows) and on neghip (real frames); RLE ratio = raw bytes / bytes on the wire.
proc throughput {dataset tf nodes encoding frames} {
    global repeats
    :b set -dataset $dataset -tf $tf -imagesz 512,512 -nodes $nodes -encoding $encoding -step 1
    :b render rotate 0,1,0 0,360:2
    :b wait
    set times {}
    set bytes {}
    set render {}
    for {set r 0} {$r < $repeats} {incr r} {
        set before [dict get [:b list status] bytes_received]
        set t0 [clock microseconds]
        :b render rotate 0,1,0 0,360:$frames
        :b wait
        lappend times [expr {([clock microseconds] - $t0) / 1e6}]
        lappend bytes [expr {[dict get [:b list status] bytes_received] - $before}]
        lappend render [dict get [::pvr::result :b] timing total_seconds]
    }
    set t [median $times]
    set b [median $bytes]
    set raw [expr {512 * 512 * 3 * $frames}]
    row throughput $dataset 512x512 $encoding $nodes $frames [format %.4f $t] [format %.2f [expr {$frames / $t}]] \
        [format %.2f [expr {$b / $t / 1e6}]] [format %.2f [expr {double($raw) / $b}]]
}
foreach encoding {rle raw} {
    throughput gen:blobs:32 $blobs_tf 1 $encoding 24
    throughput gen:blobs:32 $blobs_tf 4 $encoding 24
    throughput $neghip $neghip_tf 4 $encoding 16
}
# 4. :s tin's round trip (request to the file written here) against `pvr tin`
# run here as a process (start, read, simplify, write), interleaved rounds.
set pvr [file join $source build bin pvr]
set work [file join [file dirname $csv] .tin-bench-[pid]]
file mkdir $work
set tin_rows {}
foreach {dem eps} [list [file join $data terrain landlab_west_bijou_escarpment_129x67.asc] 1 \
                        [file join $data terrain landlab_pre_runout_DEM_80x122.asc] 0.5 \
                        [file join $data terrain landlab_SRTMGL3_boulder_240x144.asc] 5 \
                        [file join $data terrain SainteHelens.dem] 5 gen:fractal:1000x1000:1 5] {
    set session {}
    set process {}
    for {set r 0} {$r < $repeats} {incr r} {
        set t0 [clock microseconds]
        :b tin -dem $dem -epsilon $eps -check 0 -out $work/s.obj
        :b wait
        lappend session [expr {([clock microseconds] - $t0) / 1e6}]
        set t0 [clock microseconds]
        exec $pvr tin $dem --epsilon $eps --out $work/p.obj --quiet
        lappend process [expr {([clock microseconds] - $t0) / 1e6}]
    }
    set same [expr {[file size $work/s.obj] == [file size $work/p.obj]}]
    set ts [median $session]
    set tp [median $process]
    set line [join [list [file tail $dem] $eps [dict get [::pvr::result :b] triangles] [format %.4f $ts] [format %.4f $tp] \
        [format %.3f [expr {$ts / $tp}]] $same] ,]
    lappend tin_rows $line
    puts stderr "bench: tin $line"
}
file delete -force $work
:b close

set f [open [file rootname $csv]_tin.csv w]
puts $f "dem,epsilon,triangles,session_seconds,pvr_tin_seconds,session_over_pvr_tin,same_file_size"
foreach r $tin_rows { puts $f $r }
close $f

set f [open $csv w]
puts $f "measure,dataset,image,encoding,nodes,frames,median_seconds,frames_per_second,megabytes_per_second,rle_ratio"
foreach r $rows { puts $f $r }
close $f
foreach r $rows { puts $r }
