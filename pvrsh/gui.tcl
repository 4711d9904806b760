# The PVR GUI (the dissertation's Figure 47), in Tk on one pvr_session:
#   the main window   - connection, dataset, view/rotation, image size, a
#                       transfer-function editor, Render, a progress bar and a
#                       performance plot (per-frame latency, per-rank busy time);
#   .cluster          - the cluster configuration (rendering/compositing
#                       clusters and groups, nodes, balance);
#   .image            - the image window, filled as frames arrive; dragging in
#                       it turns the view (a trackball): coarse frames while
#                       the mouse moves, the full frame when it stops;
#   the terrain frame - for a DEM: the shaded relief with the TIN's edges
#                       (Figures 27-33), re-simplified as the epsilon slider moves.
# Run it with `pvrsh gui.tcl ?-host H? ?-port P? ?-tokenfile F? ?-dataset D?`.
package require Tk
package require pvr

namespace eval ::pvrgui {
    variable v
    array set v {
        host 127.0.0.1 port 7470 tokenfile {} dataset {} axis 0,1,0 start 0 end 360 frames 36
        width 256 height 256 shading none step 0.5 nodes 0 balance content mesh_balance vertices clusters {} q {}
        field density
        status "Not connected" progress 0 connected 0 busy 0 kind volume
        epsilon 5.0 feasibility weak tinstats "" tin_busy 0 tin_again 0 tin_triangles 0
        view_busy 0 view_want {} view_sent {} settings_sent 0 dragging 0 frame_sizes {}
        steps {} time_index 0 steplabel "" step_busy 0 step_want -1 step_sent -1
        frames_to sent keep_dir {}
    }
    # The trackball's orientation, a unit quaternion {w x y z}, and the last mouse position.
    variable q {1.0 0.0 0.0 0.0}
    variable mouse {0 0}
    # While dragging: frames `coarse` times smaller each way and the step coarse/2
    # times larger; coarse (2, 4 or 8) follows the frame-time budget, halving when
    # a coarse frame takes under a quarter of it, doubling when one takes longer.
    variable coarse 4
    variable frameBudgetMs 100
    # Transfer-function control points: {scalar r g b opacity}, scalar 0..255.
    variable points {{0 0 0 0 0} {40 0.2 0.3 1 0} {90 1 0.8 0.3 0.15} {180 1 1 1 0.6} {255 1 1 1 0.9}}
    variable drag -1
    variable session :pvrgui
    variable tfWidth 300 tfHeight 110
}

proc ::pvrgui::build {args} {
    variable v
    foreach {o value} $args {
        set key [string range $o 1 end]
        if {![info exists v($key)]} {
            return -code error -errorcode [list TCL LOOKUP INDEX option $o] \
                "bad option \"$o\": must be -dataset, -host, -port, or -tokenfile"
        }
        set v($key) $value
    }
    # The token file sessions use ($PVR_TOKEN_FILE, else ~/.pvr/token), shown and editable.
    if {$v(tokenfile) eq ""} { set v(tokenfile) [::pvr::default_token_file] }
    wm title . "PVR"
    wm geometry . +0+0
    ttk::frame .m -padding 6
    pack .m -fill both -expand 1

    ttk::labelframe .m.conn -text "Renderer" -padding 4
    ttk::label .m.conn.hl -text "Host"
    ttk::entry .m.conn.h -textvariable ::pvrgui::v(host) -width 14
    ttk::entry .m.conn.p -textvariable ::pvrgui::v(port) -width 6
    ttk::button .m.conn.go -text "Connect" -command ::pvrgui::connect
    grid .m.conn.hl .m.conn.h .m.conn.p .m.conn.go -padx 2
    ttk::label .m.conn.tl -text "Token file"
    ttk::entry .m.conn.t -textvariable ::pvrgui::v(tokenfile) -width 34
    grid .m.conn.tl .m.conn.t - - -sticky we -padx 2
    ttk::label .m.conn.dl -text "Dataset"
    ttk::entry .m.conn.d -textvariable ::pvrgui::v(dataset) -width 34
    ttk::button .m.conn.browse -text "Browse..." -command ::pvrgui::choose_dataset
    grid .m.conn.dl .m.conn.d - .m.conn.browse -sticky we -padx 2
    ttk::label .m.conn.kl -text "Kind"
    ttk::label .m.conn.k -textvariable ::pvrgui::v(kind)
    grid .m.conn.kl .m.conn.k - - -sticky w -padx 2
    trace add variable ::pvrgui::v(dataset) write ::pvrgui::dataset_changed
    ttk::label .m.conn.ql -text "PLOT3D Q"
    ttk::entry .m.conn.q -textvariable ::pvrgui::v(q) -width 34
    grid .m.conn.ql .m.conn.q - - -sticky we -padx 2
    ttk::label .m.conn.fl -text "Field"
    ttk::combobox .m.conn.f -textvariable ::pvrgui::v(field) -state readonly -width 12 \
        -values {density pressure velocity x-momentum y-momentum z-momentum energy}
    grid .m.conn.fl .m.conn.f - - -sticky w -padx 2
    trace add variable ::pvrgui::v(q) write ::pvrgui::dataset_changed

    ttk::labelframe .m.view -text "View" -padding 4
    foreach {key label} {axis "Axis X,Y,Z" start "Start" end "End" frames "Frames" width "Width" height "Height" step "Step"} {
        ttk::label .m.view.l$key -text $label
        ttk::entry .m.view.e$key -textvariable ::pvrgui::v($key) -width 8
    }
    grid .m.view.laxis .m.view.eaxis .m.view.lstart .m.view.estart .m.view.lend .m.view.eend -padx 2
    grid .m.view.lframes .m.view.eframes .m.view.lwidth .m.view.ewidth .m.view.lheight .m.view.eheight -padx 2
    ttk::label .m.view.lshading -text "Shading"
    ttk::combobox .m.view.shading -textvariable ::pvrgui::v(shading) -values {none phong phong-sobel} -width 10 -state readonly
    grid .m.view.lstep .m.view.estep .m.view.lshading .m.view.shading -padx 2

    ttk::labelframe .m.tf -text "Transfer function (drag points; double-click: colour)" -padding 4
    variable tfWidth
    variable tfHeight
    canvas .m.tf.c -width $tfWidth -height $tfHeight -background white -highlightthickness 0
    pack .m.tf.c
    bind .m.tf.c <ButtonPress-1> {::pvrgui::tf_press %x %y}
    bind .m.tf.c <B1-Motion> {::pvrgui::tf_drag %x %y}
    bind .m.tf.c <ButtonRelease-1> {set ::pvrgui::drag -1}
    bind .m.tf.c <Double-Button-1> {::pvrgui::tf_colour %x %y}

    ttk::labelframe .m.terrain -text "Terrain (a DEM as the dataset)" -padding 4
    ttk::label .m.terrain.el -text "Epsilon"
    ttk::scale .m.terrain.eps -from 0.5 -to 50 -variable ::pvrgui::v(epsilon) -length 160 -command ::pvrgui::epsilon_moved
    ttk::label .m.terrain.ev -textvariable ::pvrgui::v(epsilon) -width 6
    ttk::combobox .m.terrain.f -textvariable ::pvrgui::v(feasibility) -values {weak strong} -width 7 -state readonly
    ttk::label .m.terrain.stats -textvariable ::pvrgui::v(tinstats) -anchor w
    grid .m.terrain.el .m.terrain.eps .m.terrain.ev .m.terrain.f -padx 2
    grid .m.terrain.stats - - - -sticky w

    # A time series: the slider shows one step (at the current view), Play runs the steps from it on.
    ttk::labelframe .m.time -text "Time series (a .pvd, .series, pattern or glob as the dataset)" -padding 4
    ttk::scale .m.time.s -from 0 -to 1 -length 200 -variable ::pvrgui::v(time_index) -command ::pvrgui::step_moved
    ttk::label .m.time.l -textvariable ::pvrgui::v(steplabel) -width 22
    ttk::button .m.time.play -text "Play" -command ::pvrgui::play
    pack .m.time.s .m.time.l .m.time.play -side left -padx 2

    ttk::frame .m.run
    ttk::button .m.run.render -text "Render" -command ::pvrgui::render
    ttk::button .m.run.clusters -text "Clusters..." -command {wm deiconify .cluster; raise .cluster}
    ttk::progressbar .m.run.bar -mode determinate -length 200 -variable ::pvrgui::v(progress)
    # Where the frames go (section 7.2.3): sent here, kept in a folder where pvrd runs, or dropped.
    ttk::combobox .m.run.to -textvariable ::pvrgui::v(frames_to) -values {sent kept dropped} -width 8 -state readonly
    ttk::entry .m.run.keep -textvariable ::pvrgui::v(keep_dir) -width 14
    pack .m.run.render .m.run.clusters .m.run.to .m.run.keep -side left -padx 2
    pack .m.run.bar -side left -fill x -expand 1 -padx 4
    ttk::label .m.status -textvariable ::pvrgui::v(status) -anchor w

    ttk::labelframe .m.perf -text "Performance: frame latency (blue), busy time per rank (orange)" -padding 4
    canvas .m.perf.c -width 300 -height 90 -background white -highlightthickness 0
    pack .m.perf.c

    pack .m.conn .m.view .m.tf .m.terrain .m.time .m.run .m.status .m.perf -fill x -pady 3

    build_cluster_window
    toplevel .image
    wm title .image "PVR image"
    wm geometry .image +420+0
    image create photo pvrgui_image -width $v(width) -height $v(height)
    image create photo pvrgui_frame  ;# frames as they arrive, shown enlarged when coarse
    label .image.l -image pvrgui_image -background black
    pack .image.l
    bind .image.l <ButtonPress-1> {::pvrgui::drag_start %x %y}
    bind .image.l <B1-Motion> {::pvrgui::drag_move %x %y}
    bind .image.l <ButtonRelease-1> {::pvrgui::drag_end}
    draw_tf
    dataset_changed
}

# ---- the dataset chooser -------------------------------------------------------

# What a dataset is, by its name (the renderer's format registries decide): a
# DEM (simplified into a TIN), a mesh (or a PLOT3D grid with its Q file), or a volume.
proc ::pvrgui::dataset_kind {path} {
    variable v
    set kind [::pvr::wire::dataset_kind $path]
    if {$kind ne "DEM" && $v(q) ne ""} { return mesh }
    return $kind
}

# The file chooser's types: each kind's extensions, from the same registries.
proc ::pvrgui::file_types {} {
    set types {}
    foreach {label kind extra} {Volumes volume {} {Tetrahedral meshes} mesh {.bin .xyz} DEMs dem {}} {
        set extensions $extra
        foreach format [::pvr::wire::formats $kind] { lappend extensions {*}[lindex $format 1] }
        if {[llength $extensions]} { lappend types [list $label [lsort -unique $extensions]] }
    }
    lappend types {{All files} *}
}

proc ::pvrgui::dataset_changed {args} {
    variable v
    set v(kind) [dataset_kind $v(dataset)]
    set v(settings_sent) 0
    # A series' steps, read here for the slider (the renderer reads their data).
    if {[catch {::pvr::wire::series_steps $v(dataset)} v(steps)]} {
        set v(status) "Error: $v(steps)"
        set v(steps) {}
    }
    set n [llength $v(steps)]
    set state [expr {$n > 1 ? "!disabled" : "disabled"}]
    .m.time.s state $state
    .m.time.play state $state
    .m.time.s configure -to [expr {max(1, $n - 1)}]
    set v(time_index) 0
    show_step_label 0
}

# ---- time series: the step slider and Play ----------------------------------------

proc ::pvrgui::show_step_label {k} {
    variable v
    set n [llength $v(steps)]
    set v(steplabel) [expr {$n ? "step $k of [expr {$n - 1}], time [lindex $v(steps) $k 1]" : "one dataset"}]
}

proc ::pvrgui::step_moved {value} {
    variable v
    set k [expr {int(round($value))}]
    if {![llength $v(steps)] || $k == $v(step_want)} return
    set v(step_want) $k
    show_step_label $k
    if {!$v(step_busy)} send_step
}

# One step render in flight at most: the slider's latest step is the next one sent.
proc ::pvrgui::send_step {} {
    variable v
    variable session
    if {!$v(connected)} connect
    set k $v(step_want)
    set v(step_sent) $k
    lassign [view_rotation] axis angle
    if {[catch {
        if {!$v(settings_sent)} push_settings
        $session set -imagesz $v(width),$v(height) -step $v(step)
        $session render time $k,$k rotate $axis $angle,$angle
    } message]} {
        set v(status) "Error: $message"
        return
    }
    set v(step_busy) 1
    set v(status) "Step $k..."
    when_done 5 ::pvrgui::step_done
}

proc ::pvrgui::step_done {} {
    variable v
    variable session
    set v(step_busy) 0
    if {[catch {$session wait -timeout 0} message]} {
        set v(status) "Error: $message"
        return
    }
    set v(status) "Step $v(step_sent) shown"
    if {$v(step_want) != $v(step_sent)} send_step
}

# Play: the steps from the slider's on, one frame each, at the current view.
proc ::pvrgui::play {} {
    variable v
    variable session
    set n [llength $v(steps)]
    if {$n < 2} return
    if {!$v(connected)} connect
    if {$v(busy)} { set v(status) "A render is running"; return }
    set first [expr {int(round($v(time_index)))}]
    if {$first >= $n - 1} { set first 0 }
    lassign [view_rotation] axis angle
    if {[catch {
        push_settings
        $session render time $first,[expr {$n - 1}] rotate $axis $angle,$angle
    } message]} {
        set v(status) "Error: $message"
        return
    }
    set v(frames) [expr {$n - $first}]
    set v(busy) 1
    set v(progress) 0
    .m.run.bar configure -maximum $v(frames)
    set v(status) "Playing steps $first to [expr {$n - 1}]..."
    after 100 ::pvrgui::watch
}

proc ::pvrgui::choose_dataset {} {
    variable v
    set path [tk_getOpenFile -title "Dataset" -filetypes [file_types]]
    if {$path eq ""} return
    set v(dataset) $path
    # A PLOT3D grid needs its Q file: ask for it.
    if {[string tolower [file extension $path]] in {.bin .xyz} && [string match -nocase *xyz* [file tail $path]]} {
        set q [tk_getOpenFile -title "PLOT3D Q file for [file tail $path]" -initialdir [file dirname $path]]
        if {$q ne ""} { set v(q) $q }
    }
    dataset_changed
}

# ---- terrains: the epsilon slider re-simplifies ----------------------------------

proc ::pvrgui::epsilon_moved {value} {
    variable v
    set v(epsilon) [format %.2f $value]
    if {$v(kind) eq "DEM" && $v(connected)} simplify
}

# One TIN at a time: while one is made, a moved slider asks for one more (the
# latest epsilon); the values in between are never simplified.
proc ::pvrgui::simplify {} {
    variable v
    variable session
    if {!$v(connected)} connect
    if {$v(tin_busy)} { set v(tin_again) 1; return }
    set v(tin_busy) 1
    set v(tin_again) 0
    set v(tin_started) [clock milliseconds]
    if {[catch {$session tin -dem $v(dataset) -epsilon $v(epsilon) -feasibility $v(feasibility) -preview 1} message]} {
        set v(tin_busy) 0
        set v(status) "Error: $message"
        return
    }
    set v(status) "Simplifying at epsilon $v(epsilon)..."
    when_done 20 ::pvrgui::tin_done
}

# Calls `done` once the session has nothing pending, checking every `ms`
# milliseconds without blocking the GUI.
proc ::pvrgui::when_done {ms done} {
    variable session
    if {[::pvr::pending $session] > 0} { after $ms [list ::pvrgui::when_done $ms $done]; return }
    uplevel #0 $done
}

proc ::pvrgui::tin_done {} {
    variable v
    variable session
    set v(tin_busy) 0
    if {[catch {$session wait -timeout 0} message]} {
        set v(status) "Error: $message"
    } else {
        set r [::pvr::result $session]
        set v(tin_triangles) [dict get $r triangles]
        set v(tinstats) [format "%d triangles, %d vertices, max error %.3g, %.3f s (round trip %.3f s)" \
            [dict get $r triangles] [dict get $r vertices] [dict get $r check max_error] [dict get $r seconds] \
            [expr {([clock milliseconds] - $v(tin_started)) / 1000.0}]]
        set v(status) "TIN at epsilon [dict get $r epsilon]"
    }
    if {$v(tin_again)} simplify
}

# ---- the trackball ---------------------------------------------------------------

proc ::pvrgui::quaternion_multiply {a b} {
    lassign $a aw ax ay az
    lassign $b bw bx by bz
    return [list [expr {$aw*$bw - $ax*$bx - $ay*$by - $az*$bz}] [expr {$aw*$bx + $ax*$bw + $ay*$bz - $az*$by}] \
                 [expr {$aw*$by - $ax*$bz + $ay*$bw + $az*$bx}] [expr {$aw*$bz + $ax*$by - $ay*$bx + $az*$bw}]]
}

proc ::pvrgui::drag_start {x y} {
    variable v
    variable mouse
    set mouse [list $x $y]
    set v(dragging) 1
}

# A drag of (dx, dy) pixels turns the view about the screen axis across it, half
# a degree a pixel.
proc ::pvrgui::drag_move {x y} {
    variable v
    variable q
    variable mouse
    if {!$v(dragging)} return
    lassign $mouse px py
    set dx [expr {$x - $px}]
    set dy [expr {$y - $py}]
    set mouse [list $x $y]
    set length [expr {hypot($dx, $dy)}]
    if {$length == 0} return
    set half [expr {$length * 0.5 * acos(-1) / 360.0}]
    set s [expr {sin($half) / $length}]
    set q [quaternion_multiply [list [expr {cos($half)}] [expr {$dy * $s}] [expr {$dx * $s}] 0.0] $q]
    set n [expr {sqrt([tcl::mathop::+ {*}[lmap c $q {expr {$c * $c}}]])}]
    set q [lmap c $q {expr {$c / $n}}]
    request_view coarse
}

proc ::pvrgui::drag_end {} {
    variable v
    if {!$v(dragging)} return
    set v(dragging) 0
    request_view full
}

# The view as render's rotation: an axis and an angle, from the quaternion.
proc ::pvrgui::view_rotation {} {
    variable q
    lassign $q w x y z
    set w [expr {max(-1.0, min(1.0, $w))}]
    set angle [expr {2 * acos($w) * 180 / acos(-1)}]
    set s [expr {sqrt(max(0.0, 1 - $w * $w))}]
    if {$s < 1e-9} { return [list 0,1,0 0] }
    return [list [format %.9g,%.9g,%.9g [expr {$x / $s}] [expr {$y / $s}] [expr {$z / $s}]] [format %.6f $angle]]
}

# One view render in flight at most: a newer view replaces the one waiting, so a
# stale frame is never rendered; coarse while dragging, full once the mouse is up.
proc ::pvrgui::request_view {quality} {
    variable v
    set v(view_want) [list $quality {*}[view_rotation]]
    if {!$v(view_busy)} send_view
}

proc ::pvrgui::send_view {} {
    variable v
    variable session
    variable coarse
    if {!$v(connected)} connect
    lassign $v(view_want) quality axis angle
    set v(view_sent) $v(view_want)
    set w $v(width)
    set h $v(height)
    set step $v(step)
    if {$quality eq "coarse"} {
        set w [expr {max(16, $w / $coarse)}]
        set h [expr {max(16, $h / $coarse)}]
        set step [expr {$step * $coarse / 2.0}]
    }
    if {[catch {
        if {!$v(settings_sent)} push_settings
        $session set -imagesz $w,$h -step $step
        $session render rotate $axis $angle,$angle:1
    } message]} {
        set v(status) "Error: $message"
        return
    }
    set v(view_busy) 1
    set v(view_sent_ms) [clock milliseconds]
    when_done 5 ::pvrgui::view_done
}

proc ::pvrgui::view_done {} {
    variable v
    variable session
    set v(view_busy) 0
    catch {$session wait -timeout 0}
    hold_budget [lindex $v(view_sent) 0] [expr {[clock milliseconds] - $v(view_sent_ms)}]
    if {$v(view_want) ne $v(view_sent)} send_view
}

proc ::pvrgui::hold_budget {quality milliseconds} {
    variable coarse
    variable frameBudgetMs
    if {$quality ne "coarse"} return
    if {$milliseconds > $frameBudgetMs && $coarse < 8} {
        set coarse [expr {$coarse * 2}]
    } elseif {$milliseconds < $frameBudgetMs / 4 && $coarse > 2} {
        set coarse [expr {$coarse / 2}]
    }
}

proc ::pvrgui::build_cluster_window {} {
    toplevel .cluster
    wm title .cluster "PVR clusters"
    wm geometry .cluster +420+560
    ttk::frame .cluster.f -padding 6
    pack .cluster.f -fill both -expand 1
    ttk::label .cluster.f.help -text {One line per cluster: r,N or c[,N] or cache,1, then its groups (e.g. r,2 0,1)} -wraplength 280
    text .cluster.f.lines -width 30 -height 5
    ttk::label .cluster.f.nl -text "Nodes (0: what the clusters need)"
    ttk::spinbox .cluster.f.nodes -from 0 -to 4096 -textvariable ::pvrgui::v(nodes) -width 6
    ttk::radiobutton .cluster.f.content -text "Content balance" -variable ::pvrgui::v(balance) -value content
    ttk::radiobutton .cluster.f.naive -text "Naive balance" -variable ::pvrgui::v(balance) -value naive
    ttk::radiobutton .cluster.f.vertices -text "Mesh: vertex balance" -variable ::pvrgui::v(mesh_balance) -value vertices
    ttk::radiobutton .cluster.f.work -text "Mesh: work balance" -variable ::pvrgui::v(mesh_balance) -value work
    grid .cluster.f.help - -sticky w
    grid .cluster.f.lines - -sticky we
    grid .cluster.f.nl .cluster.f.nodes -sticky w
    grid .cluster.f.content .cluster.f.naive -sticky w
    grid .cluster.f.vertices .cluster.f.work -sticky w
}

# ---- transfer-function editor -------------------------------------------------

proc ::pvrgui::to_canvas {scalar opacity} {
    variable tfWidth
    variable tfHeight
    return [list [expr {$scalar / 255.0 * ($tfWidth - 10) + 5}] [expr {$tfHeight - 5 - $opacity * ($tfHeight - 10)}]]
}

proc ::pvrgui::from_canvas {x y} {
    variable tfWidth
    variable tfHeight
    set s [expr {min(255.0, max(0.0, ($x - 5) * 255.0 / ($tfWidth - 10)))}]
    set o [expr {min(1.0, max(0.0, ($tfHeight - 5 - $y) / double($tfHeight - 10)))}]
    return [list $s $o]
}

proc ::pvrgui::colour {r g b} {
    return [format #%02x%02x%02x [expr {int($r * 255)}] [expr {int($g * 255)}] [expr {int($b * 255)}]]
}

proc ::pvrgui::draw_tf {} {
    variable points
    .m.tf.c delete all
    set line {}
    foreach p $points {
        lassign $p s r g b o
        lassign [to_canvas $s $o] x y
        lappend line $x $y
    }
    .m.tf.c create line {*}$line -width 2 -fill grey40
    foreach p $points {
        lassign $p s r g b o
        lassign [to_canvas $s $o] x y
        .m.tf.c create oval [expr {$x - 5}] [expr {$y - 5}] [expr {$x + 5}] [expr {$y + 5}] -fill [colour $r $g $b] -outline black
    }
}

proc ::pvrgui::nearest {x y} {
    variable points
    set best -1
    set bestd 100.0
    set i 0
    foreach p $points {
        lassign [to_canvas [lindex $p 0] [lindex $p 4]] px py
        set d [expr {hypot($px - $x, $py - $y)}]
        if {$d < $bestd} { set best $i; set bestd $d }
        incr i
    }
    return [expr {$bestd <= 8 ? $best : -1}]
}

proc ::pvrgui::tf_press {x y} {
    variable drag
    set drag [nearest $x $y]
}

proc ::pvrgui::tf_drag {x y} {
    variable drag
    variable points
    if {$drag < 0} return
    lassign [from_canvas $x $y] s o
    set p [lindex $points $drag]
    # The ends stay at 0 and 255; inner points stay between their neighbours.
    if {$drag == 0} { set s 0 } elseif {$drag == [llength $points] - 1} { set s 255 } else {
        set s [expr {min(max($s, [lindex $points $drag-1 0] + 1), [lindex $points $drag+1 0] - 1)}]
    }
    lset points $drag [list [format %.1f $s] {*}[lrange $p 1 3] [format %.3f $o]]
    draw_tf
}

proc ::pvrgui::tf_colour {x y} {
    variable points
    set i [nearest $x $y]
    if {$i < 0} return
    lassign [lindex $points $i] s r g b o
    set c [tk_chooseColor -initialcolor [colour $r $g $b] -title "Colour at $s"]
    if {$c eq ""} return
    scan $c #%2x%2x%2x R G B
    lset points $i [list $s [expr {$R / 255.0}] [expr {$G / 255.0}] [expr {$B / 255.0}] $o]
    draw_tf
}

# The editor's points as pvr's inline transfer-function list.
proc ::pvrgui::tf_list {} {
    variable points
    set out {}
    foreach p $points { lappend out "{[join $p { }]}" }
    return [join $out " "]
}

# ---- session ----------------------------------------------------------------

proc ::pvrgui::connect {} {
    variable v
    variable session
    if {$v(connected)} { catch {$session destroy}; set v(connected) 0 }
    if {[llength [info commands $session]] == 0} {
        pvr_session $session
        if {$v(tokenfile) ne ""} { $session configure -tokenfile $v(tokenfile) }
        $session image window pvrgui_frame
        $session image callback ::pvrgui::on_image
    }
    if {[catch {$session open $v(host):$v(port)} message options]} {
        set v(status) "Connection failed: $message"
        return -options $options $message
    }
    set v(connected) 1
    set v(status) "Connected to $v(host):$v(port)"
}

# The cluster window's lines as -cluster/-group options.
proc ::pvrgui::cluster_options {} {
    set opts [list -cluster clear]
    foreach line [split [.cluster.f.lines get 1.0 end] \n] {
        set words [string trim $line]
        if {$words eq ""} continue
        lappend opts -cluster [lindex $words 0]
        if {[llength $words] > 1} { lappend opts -group [lindex $words 1] }
    }
    return $opts
}

# The main window's settings to the session (a render's, or the first view's).
proc ::pvrgui::push_settings {} {
    variable v
    variable session
    $session set -dataset $v(dataset) -tf [tf_list] -imagesz $v(width),$v(height) -shading $v(shading) \
        -step $v(step) -nodes $v(nodes) -balance $v(balance) -balance $v(mesh_balance) -q $v(q) {*}[cluster_options]
    if {$v(q) ne ""} { $session set -field $v(field) }  ;# the PLOT3D quantity to render
    # Frames kept where pvrd runs (-keep, the folder next to the menu) or dropped (-discard).
    $session set -keep [expr {$v(frames_to) eq "kept" ? $v(keep_dir) : ""}] \
        -discard [expr {$v(frames_to) eq "dropped" ? "on" : "off"}]
    set v(settings_sent) 1
}

proc ::pvrgui::render {} {
    variable v
    variable session
    if {!$v(connected)} connect
    if {$v(kind) eq "DEM"} { simplify; return }
    if {$v(busy)} { set v(status) "A render is running"; return }
    pvrgui_image configure -width $v(width) -height $v(height)
    if {[catch {
        push_settings
        $session render rotate $v(axis) $v(start),$v(end):$v(frames)
    } message options]} {
        set v(status) "Error: $message"
        return -options $options $message
    }
    set v(busy) 1
    set v(progress) 0
    .m.run.bar configure -maximum $v(frames)
    set v(status) "Rendering $v(frames) frames..."
    after 100 ::pvrgui::watch
}

# Each frame into the image window: a coarse one enlarged to the window's size.
proc ::pvrgui::on_image {session frame width height} {
    variable v
    set zoom [expr {max(1, $v(width) / $width)}]
    pvrgui_image configure -width [expr {$width * $zoom}] -height [expr {$height * $zoom}]
    pvrgui_image copy pvrgui_frame -zoom $zoom -compositingrule set
    lappend v(frame_sizes) ${width}x$height
    set v(frame_sizes) [lrange $v(frame_sizes) end-199 end]
    set v(frame_ms) [clock milliseconds]
    if {$v(busy)} {
        set v(progress) [expr {$frame + 1}]
        set v(status) "Frame [expr {$frame + 1}] of $v(frames) ($width x $height)"
    }
}

# Polls the session (without blocking the GUI) until the render is done.
proc ::pvrgui::watch {} {
    variable v
    variable session
    set status [$session list status]
    if {[dict get $status renders_pending] > 0} {
        after 100 ::pvrgui::watch
        return
    }
    set v(busy) 0
    if {[catch {$session wait -timeout 0} message]} {
        set v(status) "Error: $message"
        return
    }
    set v(status) "Done: $v(frames) frames"
    plot_performance [::pvr::result $session]
}

proc ::pvrgui::plot_performance {result} {
    set c .m.perf.c
    $c delete all
    set w [winfo reqwidth $c]
    set h [winfo reqheight $c]
    set latencies {}
    if {[dict exists $result timing frames]} {
        foreach f [dict get $result timing frames] { lappend latencies [dict get $f latency_seconds] }
    }
    set busy {}
    # One rank renders alone and reports only the count; the pipeline each rank's busy time.
    if {[dict exists $result ranks]} {
        foreach r [dict get $result ranks] {
            if {[llength $r] % 2 == 0 && [dict exists $r busy_seconds]} { lappend busy [dict get $r busy_seconds] }
        }
    }
    set top [expr {max(1e-9, [tcl::mathfunc::max 0 {*}$latencies {*}$busy])}]
    set n [llength $latencies]
    set bw [expr {$n ? ($w * 0.6) / $n : 0}]
    set i 0
    foreach t $latencies {
        set x [expr {$i * $bw}]
        $c create rectangle $x $h [expr {$x + max(1, $bw - 1)}] [expr {$h - $t / $top * ($h - 12)}] -fill steelblue -outline {}
        incr i
    }
    set m [llength $busy]
    set rw [expr {$m ? ($w * 0.38) / $m : 0}]
    set i 0
    foreach t $busy {
        set x [expr {$w * 0.62 + $i * $rw}]
        $c create rectangle $x $h [expr {$x + max(1, $rw - 1)}] [expr {$h - $t / $top * ($h - 12)}] -fill orange -outline {}
        incr i
    }
    $c create text 2 2 -anchor nw -text [format "max %.3f s" $top] -font {Helvetica 8}
}

# Started directly (pvrsh gui.tcl ...): build with the command line's options.
if {[info exists argv0] && [file tail $argv0] eq "gui.tcl"} {
    ::pvrgui::build {*}$argv
}
