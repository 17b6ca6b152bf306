#include "scene/scene_spec.hpp"

namespace swell {

namespace {

std::vector<ParameterSpec> box_members(const char* what) {
    return {
        vector("min").unit_of("m").describe(std::string("lower corner of the ") + what),
        vector("max").unit_of("m").describe(std::string("upper corner of the ") + what),
    };
}

std::vector<ParameterSpec> make_scene_members() {
    auto fluid_block = box_members("block; points sit at spacing/2 + k*spacing from min");
    fluid_block.push_back(
        vector("velocity").default_value(0.0).unit_of("m/s").describe("initial velocity"));

    auto tank = box_members("inside of the tank (the fluid's side of its walls)");
    tank.push_back(boolean("open_top")
                       .default_value(true)
                       .describe("leave the face at max of the last axis (y in 2D, z in 3D) open"));
    tank.push_back(integer("layers").default_value(0).at_least(0).describe(
        "layers of wall points; 0 = enough to cover the kernel support, ceil(support h / "
        "spacing)"));
    tank.push_back(
        vector("velocity")
            .default_value(0.0)
            .unit_of("m/s")
            .describe(
                "prescribed velocity the wall points carry in the SPH sums; they do not move"));

    auto wall_box = box_members("wall block, filled with fixed points at the fluid spacing");
    wall_box.push_back(
        vector("velocity")
            .default_value(0.0)
            .unit_of("m/s")
            .describe(
                "prescribed velocity the wall points carry in the SPH sums; they do not move"));

    return {
        integer("format")
            .default_value(scene_format_version)
            .at_least(1)
            .at_most(scene_format_version)
            .describe("version of the scene language"),
        string("name").optional().describe(
            "name of the scene and of its run folder runs/NAME: letters, digits, '_' and '-'; "
            "defaults to the file's stem (any other character made '_')"),
        string("description").default_value("").describe("what the scene shows"),
        integer("dimension")
            .at_least(2)
            .at_most(3)
            .describe("2 or 3; vectors have this many components"),
        string_list("plugin_paths")
            .default_value(Json::array())
            .describe(
                "folders searched for plugins before SWELL_PLUGIN_PATH and the installed ones; "
                "relative to the scene file"),
        object("domain", box_members("simulation box"))
            .describe("the box points live in; points that leave a closed domain stop the run"),
        vector("gravity").default_value(0.0).unit_of("m/s^2").describe("body force per unit mass"),
        object(
            "fluid",
            {
                number("rest_density")
                    .default_value(1000.0)
                    .greater_than(0)
                    .unit_of("kg/m^3")
                    .describe(
                        "reference density rho0; every point's mass is rho0 * spacing^dimension"),
                number("spacing").greater_than(0).unit_of("m").describe(
                    "lattice spacing of the points"),
                number("smoothing_ratio")
                    .default_value(1.0)
                    .greater_than(0)
                    .describe("smoothing length h over spacing (the paper uses 1)"),
                plugin("kernel", "kernel")
                    .default_value(Json{{"type", "cubic_spline"}})
                    .describe("smoothing kernel"),
                plugin("eos", "eos").describe("equation of state"),
                object_list("blocks", fluid_block)
                    .default_value(Json::array())
                    .describe("boxes filled with fluid points"),
                number("artificial_viscosity")
                    .default_value(0.0)
                    .at_least(0)
                    .describe("alpha of Monaghan's artificial viscosity; 0 (off) in the paper's "
                              "scenes, about 0.01-0.1 to damp noise in validation tanks"),
                number("riemann_dissipation")
                    .default_value(0.0)
                    .at_least(0)
                    .describe("eta of the low-dissipation Riemann solver's limiter (Zhang, Hu "
                              "and Adams 2017; docs/method.md, section 1.5): fluid pairs "
                              "closing at speed v add rho min(eta v, c0) v / 2 to their "
                              "interface pressure; 0 (off) by default, 3 in the paper"),
                boolean("no_penetration")
                    .default_value(true)
                    .describe("hold back a fluid point whose step would take it into a wall: "
                              "it keeps its distance from the wall from before the step and "
                              "moves only along it, its velocity into the wall cancelled "
                              "(counted in series.csv as held_back_WALL); false lets it through "
                              "(counted as crossed_WALL, a leak)"),
                choice("density_diffusion", {"none", "molteni_colagrossi", "fourtakas"})
                    .default_value("none")
                    .describe("a density-diffusion term in the continuity equation (delta-SPH) "
                              "over fluid pairs: 'molteni_colagrossi' (2009) or 'fourtakas' "
                              "(Fourtakas et al. 2019, DualSPHysics's DDT2: the hydrostatic "
                              "density difference is left alone); 'none' (the paper) has no "
                              "term in the loop at all"),
                number("density_diffusion_delta")
                    .default_value(0.1)
                    .greater_than(0)
                    .describe("delta of the density-diffusion term (0.1 in both papers); "
                              "read only when density_diffusion is on"),
                choice("precision", {"double", "single"})
                    .default_value("double")
                    .describe("arithmetic of the pair sums (forces and continuity): 'single' "
                              "gathers twice the values per instruction (faster; the sums "
                              "carry about 1e-7 relative error per term); positions, velocities, "
                              "densities and their integration stay in double"),
                choice("wall_density", {"continuity", "extrapolated", "rest"})
                    .default_value("continuity")
                    .describe("how wall points get their pressure and density: 'continuity' "
                              "(dynamic boundary points, density by the continuity equation: "
                              "walls of closed tanks), 'extrapolated' (from the fluid around "
                              "them plus the hydrostatic step to the wall, Adami, Hu and Adams "
                              "2012: walls under a flow that slides along them, where "
                              "continuity walls run away) or 'rest' (always rho0, so p = 0, "
                              "the paper's literal walls, which leak)"),
                boolean("wall_tension")
                    .default_value(false)
                    .describe("extrapolated walls only: let a wall point take the negative "
                              "pressure the fluid beside it holds (Adami, Hu and Adams 2012 as "
                              "written); false keeps wall pressures at or above 0, so that a "
                              "wall never pulls (docs/decisions.md, 'Wall models')"),
                vector("hydrostatic_surface")
                    .optional()
                    .unit_of("m")
                    .describe("a point of the free surface: fluid points start at the "
                              "hydrostatic pressure rho0 g.(x - surface) where positive "
                              "(density from the equation of state), and so do the continuity "
                              "walls the water touches (a fluid point within the kernel's "
                              "support): a dry floor or an obstacle away from the water stays at "
                              "rho0; absent = every point starts at rho0"),
            })
            .optional()
            .describe("the fluid; a scene without it has no fluid phases"),
        object_list("walls", wall_box)
            .default_value(Json::array())
            .describe("fixed boundary points"),
        object_list("tanks", tank)
            .default_value(Json::array())
            .describe(
                "boxes walled on every side (but the top, when open) with fixed boundary points"),
        object_list(
            "bodies",
            {
                string("name").optional().describe("name for its series file; default body<N>"),
                object_list("boxes", box_members("box, in the scene frame at t = 0; boxes "
                                                 "must not overlap"))
                    .describe("the body's shape: a union of boxes filled with points at "
                              "the fluid spacing"),
                number("density").greater_than(0).unit_of("kg/m^3").describe(
                    "the body's density; mass and inertia follow from the boxes"),
                vector("rotation_degrees")
                    .with_length(3)
                    .default_value(0.0)
                    .describe("initial rotation about the centre of mass: about x, then y, then z "
                              "(2D: z only)"),
                vector("velocity")
                    .default_value(0.0)
                    .unit_of("m/s")
                    .describe("initial velocity of the centre of mass"),
                vector("angular_velocity")
                    .with_length(3)
                    .default_value(0.0)
                    .unit_of("rad/s")
                    .describe("initial angular velocity (space frame)"),
                number("hold_until")
                    .default_value(0.0)
                    .at_least(0)
                    .unit_of("s")
                    .describe("the body is held fixed (its points act as walls) until this time"),
                string_list("hold_free")
                    .default_value(Json::array())
                    .describe("what stays free while the body is held: any of x, y, z (moving "
                              "along a scene axis) and rx, ry, rz (turning about one); e.g. "
                              "[\"y\", \"rx\"] lets a board float up and pitch during a "
                              "relaxation while it may not drift; default: nothing (fixed); "
                              "the controller starts at hold_until either way"),
                string_list("locked")
                    .default_value(Json::array())
                    .describe("what stays held for the whole run, after hold_until too: any of "
                              "x, y, z, rx, ry, rz; e.g. [\"x\", \"ry\", \"rz\"] keeps a "
                              "surfboard from drifting and yawing across a periodic channel "
                              "(the steering a surfer does and the paper's planar controller "
                              "leaves out); default: nothing"),
                plugin("integrator", "rigid_integrator")
                    .default_value(Json{{"type", "omelyan_leapfrog"}})
                    .describe("how the body is advanced"),
                plugin("controller", "controller")
                    .optional()
                    .describe("forces at body-fixed points; none when absent"),
                boolean("volume_correction")
                    .default_value(true)
                    .describe(
                        "scale each point's force by c_V = h^n / V_i (the paper); false: c_V = 1, "
                        "which keeps action and reaction equal"),
                number("contact_period_steps")
                    .default_value(20.0)
                    .greater_than(2.0)
                    .describe("walls push a body that reaches them with a spring-damper "
                              "of whole-body stiffness M (2 pi / (N tau))^2 shared among its "
                              "points in contact: N, the contact's period in time steps (the "
                              "leapfrog needs N > pi); a body stops within N tau / (2 pi) per "
                              "m/s of impact speed (1.6 mm at N = 20 and the paper's tau)"),
                number("contact_damping_ratio")
                    .default_value(1.0)
                    .at_least(0.0)
                    .describe("damping of that spring-damper relative to critical (1: no "
                              "rebound)"),
                choice("force_reading", {"pressure", "literal"})
                    .default_value("pressure")
                    .describe("'pressure': f_i from the pressure only and the weight at the "
                              "centre of mass (docs/method.md, section 5.2); 'literal': the "
                              "paper's formula "
                              "as printed, with -m_i c_V b_i and no separate weight"),
            })
            .default_value(Json::array())
            .describe("rigid bodies, moved by the fluid and pushing back on it"),
        plugin_list("boundaries", "boundary")
            .default_value(Json::array())
            .describe("boundary conditions (periodic axes, inflow, outflow, ...)"),
        object(
            "time",
            {
                number("step").greater_than(0).unit_of("s").describe(
                    "time step tau; under step_rule 'cfl' the longest step allowed"),
                number("end").greater_than(0).unit_of("s").describe(
                    "simulated time at which the run stops"),
                choice("step_rule", {"fixed", "cfl"})
                    .default_value("fixed")
                    .describe("'fixed': every step is /time/step (the paper's tau); 'cfl': each "
                              "step from the state after its forces, DualSPHysics's rule tau = "
                              "cfl min(sqrt(h/|a|max), h/(max(c0, 10|u|max) + h max_ij(u_ij.r_ij/"
                              "(r_ij^2 + 0.01 h^2)))) over the fluid and wall points and the "
                              "fluid's pairs, no longer than /time/step and cut to end at "
                              "/time/end; the run stops if it falls below a thousandth of its "
                              "first step"),
                number("cfl").default_value(0.2).greater_than(0).at_most(1).describe(
                    "the Courant number of step_rule 'cfl' (DualSPHysics's default 0.2)"),
            })
            .describe("time stepping"),
        object("output",
               {
                   number("every").default_value(0.0).at_least(0).unit_of("s").describe(
                       "simulated time between frames; 0 writes only the first and last"),
                   boolean("vtk").default_value(true).describe(
                       "write .vtu frames and a .pvd collection"),
                   number("progress_seconds")
                       .default_value(2.0)
                       .greater_than(0)
                       .unit_of("s")
                       .describe("wall time between progress lines when not on a terminal"),
                   number_list("checkpoint_times")
                       .default_value(Json::array())
                       .unit_of("s")
                       .describe("simulated times at which to save the whole state as "
                                 "checkpoint_tTIME.checkpoint (e.g. [1.5], the end of the "
                                 "relaxation); `swell run SCENE --from FILE` continues from one"),
                   boolean("final_checkpoint")
                       .default_value(true)
                       .describe("save the state at the end as final.checkpoint"),
                   integer("checkpoint_every_steps")
                       .default_value(0)
                       .at_least(0)
                       .describe("save a rolling checkpoint (rolling_STEP.checkpoint) at every "
                                 "step that is a multiple of this; 0 = off. The two newest are "
                                 "kept, a finished run removes them; `swell run --resume "
                                 "FOLDER` continues from the newest. SIGINT or SIGTERM always "
                                 "writes one"),
                   number("checkpoint_every_seconds")
                       .default_value(0.0)
                       .at_least(0)
                       .unit_of("s")
                       .describe("save a rolling checkpoint when this much wall time has passed "
                                 "since the last one (or the start); 0 = off. Either this or "
                                 "checkpoint_every_steps may fire"),
               })
            .default_value(Json::object())
            .describe("what the run writes into its folder"),
        object("probes",
               {
                   number("every").default_value(0.0).at_least(0).unit_of("s").describe(
                       "simulated time between samples; 0 = every step"),
                   choice("front", {"none", "x", "y", "z"})
                       .default_value("none")
                       .describe("record the surge front: the largest coordinate of a fluid point "
                                 "along this "
                                 "axis plus half a spacing"),
                   object_list(
                       "pressure",
                       {vector("point").unit_of("m").describe("where to sample"),
                        vector("normal").optional().describe(
                            "a sensor on a face: the face's normal, pointing into the fluid; only "
                            "the fluid on that side is seen (around the face's edge or behind it "
                            "is not), and the sensor reads 0 while it is dry"),
                        number("min_kernel_sum")
                            .default_value(0.25)
                            .greater_than(0)
                            .describe("a face sensor reads 0 (dry) while sum V_j W of the fluid on "
                                      "its side is below this; a wet sensor on a face has about "
                                      "0.5; read only with a normal")})
                       .default_value(Json::array())
                       .describe("record the fluid's pressure at points (Shepard-normalised SPH "
                                 "interpolation over fluid points), or on faces with a normal"),
                   object_list("surface",
                               {vector("min").unit_of("m").describe("a corner of the gauge's box"),
                                vector("max").unit_of("m").describe("the opposite corner"),
                                choice("up", {"x", "y", "z"})
                                    .default_value("y")
                                    .describe("the axis the surface height is measured along")})
                       .default_value(Json::array())
                       .describe("record the free-surface height over boxes (a wave gauge): the "
                                 "box's bottom plus the volume m/rho of the fluid points in it "
                                 "divided by its cross-section; a box reaching above the surface "
                                 "and across the flow's width gives a depth that one splash point "
                                 "cannot move"),
                   object_list("height",
                               {vector("foot").unit_of("m").describe(
                                    "the gauge's foot, on the floor: heights are measured from it"),
                                choice("up", {"x", "y", "z"})
                                    .default_value("y")
                                    .describe("the axis the gauge's line runs along from its foot"),
                                number("length").greater_than(0).unit_of("m").describe(
                                    "the line's length; a height reads at most this")})
                       .default_value(Json::array())
                       .describe("record the water's height along lines (a wave gauge's wire): the "
                                 "highest point of the line where the fluid's kernel sum "
                                 "sum V_j W crosses 0.5, above the foot; it moves smoothly with "
                                 "the points (a volume count moves in steps of one point)"),
               })
            .default_value(Json::object())
            .describe("time series written to probes.csv (no file when nothing is asked for)"),
        object("checks",
               {
                   number("min_density_ratio")
                       .default_value(0.5)
                       .greater_than(0)
                       .at_most(1)
                       .describe("stop the run when a fluid point's rho/rho0 falls below this"),
                   number("max_density_ratio")
                       .default_value(1.5)
                       .at_least(1)
                       .describe("stop the run when a fluid point's rho/rho0 exceeds this"),
               })
            .default_value(Json::object())
            .describe("blow-up detection"),
        object("performance",
               {
                   integer("sort_every")
                       .default_value(20)
                       .at_least(0)
                       .describe("steps between sorts of the points into cell order (neighbours "
                                 "then sit close in memory); 0 = never. Results differ from an "
                                 "unsorted run only by rounding"),
               })
            .default_value(Json::object())
            .describe("how the run is computed, not what: no physics here"),
    };
}

}  // namespace

const std::vector<ParameterSpec>& scene_members() {
    static const std::vector<ParameterSpec> members = make_scene_members();
    return members;
}

}  // namespace swell
