// The project's water model (hcm_swim/fluid.py, FluidModel.apply) as a MuJoCo engine plugin.
//
// One instance carries the panels of one model: small pieces of surface, each with a point, a unit
// face normal and its own coefficients (fluid.PanelSet). Its compute callback runs inside
// mj_passive, after mj_fwdPosition has built and factored M and mj_comVel the body velocities:
// it adds the water's generalized forces to qfrc_passive and the added mass to M (refactored), so
// a plain mj_step swims. SI units throughout.
//
// Panel data come from the instance's config attributes, read once at init (numbers as
// space-separated strings, bodies and flexes by name). hcm_swim/water_plugin.py writes them from a
// fluid.PanelSet; the attributes are listed in water_config.c.

#ifndef HCM_SWIM_NATIVE_WATER_H_
#define HCM_SWIM_NATIVE_WATER_H_

#include <mujoco/mujoco.h>

#define HCM_WATER_PLUGIN_NAME "hcm.water"

// One plugin instance: configuration read at init, then per-step scratch (no allocation per step).
typedef struct hcmWater_ {
  // ---- configuration
  int npanel;                  // K panels
  mjtNum density;              // rho [kg/m^3]
  mjtNum viscosity;            // nu [m^2/s]
  int drag, friction, added_mass, buoyancy, trailing_edge, kirchhoff;  // fluid.FluidTerms
  int lateral_body;            // body whose y axis the ribbon's rest normal follows (the head)

  int* panel_body;             // (K)   body each panel moves with
  int* panel_vertex;           // (K)   global flex vertex id (ribbon panel) or -1 (rigid panel)
  int* panel_neighbour;        // (K*2) global flex vertex ids whose difference is the tangent
  int* neighbour_panel;        // (K*2) the panels at those vertices (their velocities: dt/dt)
  mjtNum* local_point;         // (K*3) in the body frame (rigid panels) [m]
  mjtNum* local_normal;        // (K*3) unit, in the body frame (rigid panels) [-]
  mjtNum* drag_area;           // (K)   C_D times the face area, one side [m^2]
  mjtNum* wetted_area;         // (K)   area skin friction acts on, both sides [m^2]
  mjtNum* friction_length;     // (K)   length L of the Reynolds number Re_L [m]
  mjtNum* panel_added_mass;    // (K)   added mass along the normal m_a [kg]
  mjtNum* volume;              // (K)   displaced volume [m^3]

  // rigid panels with added mass, grouped by body (Kirchhoff's terms act per body)
  int ngroup;
  int* group_body;             // (ngroup) the body
  int* group_adr;              // (ngroup) first index into group_panel
  int* group_num;              // (ngroup) number of its panels
  int* group_panel;            // panel indices, grouped

  // trailing edge (te_body < 0: none)
  int te_body;
  mjtNum te_point[3];          // in te_body's frame [m]
  mjtNum te_tangent[3];        // unit tangent towards the edge, te_body's frame [-]
  mjtNum te_normal[3];         // unit normal, te_body's frame [-]
  mjtNum te_mass;              // added mass per unit length at the edge [kg/m]

  // the kinematic tree the panels hang on: every body on a panel's (or the edge's) chain and
  // its DOFs, ascending; per DOF, its ancestor DOFs (itself first) and their entries in d->M
  int nbody;
  int* bodies;                 // (nbody)
  int ndof;
  int* dofs;                   // (ndof)
  int* ancestor_adr;           // (ndof+1) start of each DOF's list in ancestor_dof / ancestor_M
  int* ancestor_dof;           // the DOF and its ancestors, upwards
  int* ancestor_M;             // address of (dof, ancestor) in d->M; -1 where MuJoCo stores none

  // ---- per-step scratch
  mjtNum* point;               // (K*3) world panel points [m]
  mjtNum* normal;              // (K*3) world unit face normals [-]
  mjtNum* velocity;            // (K*3) world panel velocities [m/s]
  mjtNum* normal_rate;         // (K*3) dn/dt [1/s]
  mjtNum* force;               // (K*3) total force on each panel [N]
  mjtNum* body_wrench;         // (nbody_model*6) torque:force about the tree's com [N m, N]
  mjtNum* body_inertia;        // (nbody_model*36) added-mass composite spatial inertia [kg, ...]
  mjtNum* body_acc;            // (nbody_model*6) velocity-product spatial acceleration [1/s^2, m/s^2]

  // M as MuJoCo built it and as this instance left it: an mj_forwardSkip past the position
  // stage reuses M, which must then not receive the added mass twice
  int nM;
  mjtNum* M_built;
  mjtNum* M_left;
  int M_left_valid;
} hcmWater;

// The config attributes an instance reads (water_config.c).
extern const char* const hcm_water_attributes[];
extern const int hcm_water_nattribute;

// Reads instance `instance` of model m; NULL (after an mju_warning naming the problem) if invalid.
hcmWater* hcm_water_create(const mjModel* m, int instance);

// Frees an instance (NULL is fine).
void hcm_water_destroy(hcmWater* w);

// Registers the plugin "hcm.water" with MuJoCo (called once when the library is loaded).
void hcm_water_register_plugin(void);

#endif  // HCM_SWIM_NATIVE_WATER_H_
